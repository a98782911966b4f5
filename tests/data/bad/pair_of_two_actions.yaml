# A complementary pair must share its action: rule 2 moves BACKWARD.
sbl: world-model
version: 1
actions: [FORWARD, BACKWARD]
rules:
  - id: "1"
    when: (RedWall, %, 0) AND (WhiteFloor, %, 0)
    action: FORWARD
    then: (RedWall, >) OR NOT (WhiteFloor, ~)
    complement: "2"
  - id: "2"
    when: (RedWall, %, 0) AND NOT (WhiteFloor, %, 0)
    action: BACKWARD
    then: (RedWall, <=) AND (WhiteFloor, ~)
    complement: "1"
