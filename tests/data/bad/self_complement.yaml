sbl: world-model
version: 1
actions: [FORWARD]
rules:
  - id: "1"
    when: (RedWall, %, 0)
    action: FORWARD
    then: (RedWall, >)
    complement: "1"
