sbl: world-model
version: 1
actions: [FORWARD, BACKWARD]
provenance: {world: box, seed: "7"}
rules:
  - id: 1
    when: (RedWall, %, 0)
    action: FORWARD
    then: (RedWall, >)
    explore: yes
