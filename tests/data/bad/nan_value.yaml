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
        RedWall: {size: .nan, x: 160, y: 70}
    after_past:
      features:
        RedWall: {size: 5000, x: 160, y: 70}
