sbl: world-model
version: 1
actions: [FORWARD, BACKWARD]
rules:
  - id: '1'
    when: (RedWall, %, 0)
    action: FORWARD
    then: (RedWall, >)
learner:
  seed: 7
  rng_state: 209742087758353479161695787878859462812
  rng_inc: 278272906083703887290699702293328866393
  next_rule_id: 0
  plan:
    - action: FORWARD
      rules: ['1', '4']
      expected: {features: {RedWall: {size: 4800, x: 160, y: 70}}}
  explore_action: LEFT
