sbl: world-model
version: 1
actions: [FORWARD, BACKWARD, LEFT, RIGHT]
priority: ['%', '~', x>, x<, '>', <, '=']
provenance: {world: box, seed: null, sbl_version: 0.1.0}
rules:
  - id: '1'
    when: (RedWall, %, 0) AND (WhiteFloor, %, 0)
    action: FORWARD
    then: (RedWall, >) OR NOT (WhiteFloor, ~)
    complement: '3'
  - id: '2'
    when: (RedWall, %, 0) AND (RedWall, >, 120) AND (WhiteFloor, %, 0)
    action: BACKWARD
    then: (RedWall, <)
    complement: '4'
  - id: '3'
    when: (RedWall, %, 0) AND NOT (WhiteFloor, %, 0)
    action: FORWARD
    then: (RedWall, <=) AND (WhiteFloor, ~)
    complement: '1'
  - id: '4'
    when: (RedWall, %, 0) AND NOT ((RedWall, >, 120) AND (WhiteFloor, %, 0))
    action: BACKWARD
    then: (RedWall, >=)
    complement: '2'
  - id: '5'
    when: (RedWall, %, 0)
    action: FORWARD
    then: (WhiteFloor, ~)
    abstract: true
    sources: ['1', '3']
