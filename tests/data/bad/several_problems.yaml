sbl: world-model
version: 1
actions: [FORWARD, FORWARD]
rules:
  - id: "1"
    when: (RedWall, %, 0)
    action: FORWARD
    then: (RedWall, >>)
    abstract: "no"
  - id: "two words"
    when: (RedWall, %, 0)
    action: FORWARD
    then: (RedWall, <)
