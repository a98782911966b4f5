sbl: world-model
version: 1
actions: [FORWARD, BACKWARD]
rules:
  - id: "1"
    when: (RedWall, %, 0) AND
      ((WhiteFloor, %, 0) OR (BlueWall, ~, 0)
    action: FORWARD
    then: (RedWall, >)
