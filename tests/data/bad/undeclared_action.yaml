sbl: world-model
version: 1
actions: [FORWARD, BACKWARD]
rules:
  - id: "1"
    when: (RedWall, %, 0)
    action: LEFT
    then: (RedWall, x>)
