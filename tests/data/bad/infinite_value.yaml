sbl: world-model
version: 1
actions: [FORWARD, BACKWARD]
rules:
  - id: "1"
    when: {feature: RedWall, op: ">", value: .inf}
    action: FORWARD
    then: (RedWall, >)
