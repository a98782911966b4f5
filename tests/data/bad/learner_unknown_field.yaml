sbl: world-model
version: 1
actions: [FORWARD]
rules:
  - id: '1'
    when: (RedWall, %, 0)
    action: FORWARD
    then: (RedWall, >)
learner:
  seed: 7
  rng_state: 209742087758353479161695787878859462812
  rng_inc: 278272906083703887290699702293328866393
  next_rule_id: 2
  plan:
    - action: FORWARD
      rules: ['1']
      expected: {features: {RedWall: {size: 4800, x: 160, y: 70}}}
  goal_scen: {features: {RedWall: {size: 7200, x: 160, y: 70}}}
