sbl: world-model
version: 1
actions: [FORWARD, BACKWARD]
rules:
  - id: "1"
    when:
      and:
        - {feature: RedWall, op: "%"}
        - {feature: WhiteFloor, op: "=>", value: 10}
    action: FORWARD
    then: (RedWall, >)
