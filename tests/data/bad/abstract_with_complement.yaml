sbl: world-model
version: 1
actions: [FORWARD, BACKWARD]
rules:
  - id: "5"
    when: (RedWall, %, 0)
    action: FORWARD
    then: (WhiteFloor, ~)
    abstract: true
    complement: "6"
