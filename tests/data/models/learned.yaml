sbl: world-model
version: 1
actions: [a1, a2, a3, a4]
priority: ['%', '~', x>, x<, '>', <, '=']
provenance: {world: symbolic, seed: 4, sbl_version: 0.1.0}
rules:
  - id: '1'
    when: NOT ((GreenWall, %, 0) AND NOT (RedWall, %, 0)) AND (YellowWall, ~, 0)
    action: a3
    then: NOT (RedWall, ~) OR (YellowWall, %)
    complement: '3'
    explore: true
    before_past:
      features:
        RedWall: {size: 4800, x: 160, y: 70}
        WhiteFloor: {size: 3000, x: 160, y: 200}
      sensors: {Range: 30}
    after_past:
      features:
        WhiteFloor: {size: 3000, x: 160, y: 200}
        YellowWall: {size: 3600, x: 160, y: 70}
      sensors: {Range: 30}
  - id: '2'
    when: NOT ((BlueWall, %, 0) AND NOT (YellowWall, %, 0)) AND (GreenWall, ~, 0)
    action: a3
    then: (GreenWall, %) OR NOT (YellowWall, ~)
    complement: '11'
    explore: true
    before_past:
      features:
        RedWall: {size: 4800, x: 160, y: 70}
        WhiteFloor: {size: 3000, x: 160, y: 200}
      sensors: {Range: 30}
    after_past:
      features:
        WhiteFloor: {size: 3000, x: 160, y: 200}
        YellowWall: {size: 3600, x: 160, y: 70}
      sensors: {Range: 30}
  - id: '3'
    when: (GreenWall, %, 0) AND NOT (RedWall, %, 0) AND (YellowWall, ~, 0)
    action: a3
    then: (RedWall, ~) AND (YellowWall, ~)
    complement: '1'
    explore: true
    before_past:
      features:
        GreenWall: {size: 6000, x: 160, y: 70}
        WhiteFloor: {size: 3000, x: 160, y: 200}
      sensors: {Range: 20}
    after_past:
      features:
        BlueWall: {size: 7200, x: 160, y: 70}
      sensors: {Range: 0}
  - id: '4'
    when: (YellowWall, ~, 0)
    action: a3
    then: (RedWall, ~)
    abstract: true
    sources: ['1', '3']
  - id: '5'
    when: (BlueWall, ~, 0) AND NOT (NOT (GreenWall, %, 0) AND (RedWall, %, 0))
    action: a3
    then: (BlueWall, %) OR NOT (GreenWall, ~)
    complement: '14'
    explore: true
    before_past:
      features:
        GreenWall: {size: 6000, x: 160, y: 70}
        WhiteFloor: {size: 3000, x: 160, y: 200}
      sensors: {Range: 20}
    after_past:
      features:
        BlueWall: {size: 7200, x: 160, y: 70}
      sensors: {Range: 0}
  - id: '6'
    when: (BlueWall, %, 0) AND (BlueWall, >, 4200)
    action: a4
    then: (BlueWall, <)
    complement: '7'
    before_past:
      features:
        BlueWall: {size: 4800, x: 160, y: 70}
        WhiteFloor: {size: 3000, x: 160, y: 200}
      sensors: {Range: 30}
    after_past:
      features:
        BlueWall: {size: 3600, x: 160, y: 70}
        WhiteFloor: {size: 3000, x: 160, y: 200}
      sensors: {Range: 30}
  - id: '7'
    when: (BlueWall, %, 0) AND NOT (BlueWall, >, 4200)
    action: a4
    then: (BlueWall, >=)
    complement: '6'
    explore: true
    before_past:
      features:
        BlueWall: {size: 3600, x: 160, y: 70}
        WhiteFloor: {size: 3000, x: 160, y: 200}
      sensors: {Range: 30}
    after_past:
      features:
        BlueWall: {size: 3600, x: 160, y: 70}
        WhiteFloor: {size: 3000, x: 160, y: 200}
      sensors: {Range: 30}
  - id: '8'
    when: (BlueWall, %, 0) AND (WhiteFloor, %, 0)
    action: a2
    then: (BlueWall, >) OR NOT (WhiteFloor, ~)
    complement: '9'
    before_past:
      features:
        BlueWall: {size: 6000, x: 160, y: 70}
        WhiteFloor: {size: 3000, x: 160, y: 200}
      sensors: {Range: 20}
    after_past:
      features:
        BlueWall: {size: 7200, x: 160, y: 70}
      sensors: {Range: 10}
  - id: '9'
    when: (BlueWall, %, 0) AND NOT (WhiteFloor, %, 0)
    action: a2
    then: (BlueWall, <=) AND (WhiteFloor, ~)
    complement: '8'
    explore: true
    before_past:
      features:
        BlueWall: {size: 7200, x: 160, y: 70}
      sensors: {Range: 0}
    after_past:
      features:
        BlueWall: {size: 7200, x: 160, y: 70}
      sensors: {Range: 0}
  - id: '10'
    when: (BlueWall, %, 0)
    action: a2
    then: (WhiteFloor, ~)
    abstract: true
    sources: ['8', '9']
  - id: '11'
    when: (BlueWall, %, 0) AND (GreenWall, ~, 0) AND NOT (YellowWall, %, 0)
    action: a3
    then: (GreenWall, ~) AND (YellowWall, ~)
    complement: '2'
    explore: true
    before_past:
      features:
        BlueWall: {size: 7200, x: 160, y: 70}
      sensors: {Range: 0}
    after_past:
      features:
        RedWall: {size: 4800, x: 160, y: 70}
        WhiteFloor: {size: 3000, x: 160, y: 200}
      sensors: {Range: 30}
  - id: '12'
    when: (GreenWall, ~, 0)
    action: a3
    then: (YellowWall, ~)
    abstract: true
    sources: ['2', '11']
  - id: '13'
    when: NOT (NOT (BlueWall, %, 0) AND (YellowWall, %, 0)) AND (RedWall, ~, 0)
    action: a3
    then: NOT (BlueWall, ~) OR (RedWall, %)
    complement: '16'
    explore: true
    before_past:
      features:
        BlueWall: {size: 7200, x: 160, y: 70}
      sensors: {Range: 0}
    after_past:
      features:
        RedWall: {size: 4800, x: 160, y: 70}
        WhiteFloor: {size: 3000, x: 160, y: 200}
      sensors: {Range: 30}
  - id: '14'
    when: (BlueWall, ~, 0) AND NOT (GreenWall, %, 0) AND (RedWall, %, 0)
    action: a3
    then: (BlueWall, ~) AND (GreenWall, ~)
    complement: '5'
    explore: true
    before_past:
      features:
        RedWall: {size: 4800, x: 160, y: 70}
        WhiteFloor: {size: 3000, x: 160, y: 200}
      sensors: {Range: 30}
    after_past:
      features:
        WhiteFloor: {size: 3000, x: 160, y: 200}
        YellowWall: {size: 3600, x: 160, y: 70}
      sensors: {Range: 30}
  - id: '15'
    when: (BlueWall, ~, 0)
    action: a3
    then: (GreenWall, ~)
    abstract: true
    sources: ['5', '14']
  - id: '16'
    when: NOT (BlueWall, %, 0) AND (RedWall, ~, 0) AND (YellowWall, %, 0)
    action: a3
    then: (BlueWall, ~) AND (RedWall, ~)
    complement: '13'
    explore: true
    before_past:
      features:
        WhiteFloor: {size: 3000, x: 160, y: 200}
        YellowWall: {size: 3600, x: 160, y: 70}
      sensors: {Range: 30}
    after_past:
      features:
        GreenWall: {size: 6000, x: 160, y: 70}
        WhiteFloor: {size: 3000, x: 160, y: 200}
      sensors: {Range: 20}
  - id: '17'
    when: (RedWall, ~, 0)
    action: a3
    then: (BlueWall, ~)
    abstract: true
    sources: ['13', '16']
learner:
  seed: 4
  rng_state: 209742087758353479161695787878859462812
  rng_inc: 278272906083703887290699702293328866393
  rng_has_uint32: 0
  rng_uinteger: 749591262
  next_rule_id: 18
  actions: 22
  predictions: 29
  surprises: 10
  created: 6
  splits: 6
  refinements: 4
  unexplained: 0
  plans: 1
  goals_reached: 0
  observation:
    features:
      WhiteFloor: {size: 3000, x: 160, y: 200}
      YellowWall: {size: 3600, x: 160, y: 70}
    sensors: {Range: 30}
  goal_scene:
    features:
      GreenWall: {size: 7200, x: 160, y: 70}
    sensors: {Range: 10}
  explore_action: a3
  explore_remaining: 0
  plan_failed_at:
    features:
      RedWall: {size: 4800, x: 160, y: 70}
      WhiteFloor: {size: 3000, x: 160, y: 200}
    sensors: {Range: 30}
  plan_failed_model: 332628772836534909
  failed_transitions:
    - before:
        features:
          BlueWall: {size: 7200, x: 160, y: 70}
        sensors: {Range: 0}
      rules: ['1', '11', '13', '17']
  setbacks: 2
  exploring: 0
  settings:
    learner:
      reasons: evidence
      semantic_duplicates: true
      verify: false
    planner:
      budget: 600
      max_length: 30
      abstract: true
      magnitudes: last
      combinations: 4
      uncertainty_cost: 1.0
      reliability_cost: 1.0
    acting:
      explore_by: action
      approach: 'off'
      step_check: forecast
      patience: 3
      detour: 3
      until: seen
    beyond:
      branching: false
      max_branches: 4
      priority_learning: null
      feature_abstraction: false
      success_rates: false
      forget: false
      forget_threshold: 0.3
      forget_min_trials: 8
      forget_horizon: 32
