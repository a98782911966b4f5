# yaml-language-server: $schema=../../../schemas/world-model.schema.json
#
# A hand-written world model: the paper's Rules 1 and 3 (a complementary
# pair) and the abstract Rule 5, with clauses in both forms a file accepts.
sbl: world-model
version: 1
actions: [FORWARD, BACKWARD, LEFT, RIGHT]
priority: ["%", "~", "x>", "x<", ">", "<", "="]
provenance: {world: box, seed: 7, sbl_version: 0.1.0}
rules:
  - id: "1"
    when: (RedWall, %, 0) AND (WhiteFloor, %, 0)   # notation, as the paper prints it
    action: FORWARD
    then: (RedWall, >) OR NOT (WhiteFloor, ~)
    complement: "3"
    before_past:
      features:
        RedWall: {size: 4200, x: 160, y: 70}
        WhiteFloor: {size: 9000, x: 160, y: 200}
      sensors: {Range: 190}
    after_past:
      features:
        RedWall: {size: 5100, x: 160, y: 72}
        WhiteFloor: {size: 7000, x: 160, y: 210}
      sensors: {Range: 150}
  - id: "3"
    when:                                          # the same kind of clause, structured
      and:
        - {feature: RedWall, op: "%"}
        - not: {feature: WhiteFloor, op: "%", value: 0}
    action: FORWARD
    then:
      and:
        - {feature: RedWall, op: "<="}
        - (WhiteFloor, ~)                          # forms mix freely
    complement: "1"
  - id: "5"
    when: (RedWall, %, 0)
    action: FORWARD
    then: (WhiteFloor, ~)
    abstract: true
    sources: ["1", "3"]
  - id: R7
    when: true                                     # TRUE: holds everywhere
    action: LEFT
    then: >-
      (RedWall, x>) OR
      (BlueWall, x>)
    explore: true
