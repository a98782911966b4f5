# Abstract rule 5 keeps the pair's shared condition but predicts (RedWall, >),
# which is not the difference of the predictions of rules 1 and 3.
sbl: world-model
version: 1
actions: [FORWARD]
rules:
  - id: "1"
    when: (RedWall, %, 0) AND (WhiteFloor, %, 0)
    action: FORWARD
    then: (RedWall, >) OR NOT (WhiteFloor, ~)
    complement: "3"
  - id: "3"
    when: (RedWall, %, 0) AND NOT (WhiteFloor, %, 0)
    action: FORWARD
    then: (RedWall, <=) AND (WhiteFloor, ~)
    complement: "1"
  - id: "5"
    when: (RedWall, %, 0)
    action: FORWARD
    then: (RedWall, >)
    abstract: true
    sources: ["1", "3"]
