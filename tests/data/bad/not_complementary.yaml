# A complementary pair whose predictions are not complements: rule 2 predicts
# (RedWall, >) as rule 1 does, where a split must predict NOT (RedWall, >).
sbl: world-model
version: 1
actions: [FORWARD]
rules:
  - id: "1"
    when: (RedWall, %, 0) AND (WhiteFloor, %, 0)
    action: FORWARD
    then: (RedWall, >) OR NOT (WhiteFloor, ~)
    complement: "2"
  - id: "2"
    when: (RedWall, %, 0) AND NOT (WhiteFloor, %, 0)
    action: FORWARD
    then: (RedWall, >) AND (WhiteFloor, ~)
    complement: "1"
