# The smallest useful model: everything but sbl, version and the rules has a default.
sbl: world-model
version: 1
rules:
  - id: "1"
    when: (RedWall, %, 0)
    action: FORWARD
    then: (RedWall, >)
