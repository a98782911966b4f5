sbl: world-model
version: 1
actions: [FORWARD, BACKWARD]
rules:
  - id: "1"
    when: (RedWall, %, 0)
    action: FORWARD
    then: (RedWall, >)
    before_past:
      features:
        RedWall: {size: -5, x: 160, y: 70, z: 3}
      sensors: {Range: 190, RedWall: 3}
