sbl: world-model
version: 1
actions: [FORWARD, BACKWARD, LEFT, RIGHT]
priority: ['%', '~', '>', <, '=']
provenance: {world: 'catalogue world #2', seed: 42, sbl_version: 0.1.0}
rules:
  - id: E1
    when: (BlueWall, %, 0)
    action: LEFT
    then: (BlueWall, x>)
    before_past:
      features:
        BlueWall: {size: 2000, x: 100, y: 60}
        WhiteFloor: {size: 9000, x: 160, y: 200}
      sensors: {Range: 120}
    after_past:
      features:
        BlueWall: {size: 2000, x: 140, y: 60}
        WhiteFloor: {size: 9000, x: 160, y: 200}
      sensors: {Range: 118}
  - id: E2
    when: (BlueWall, ~, 0)
    action: RIGHT
    then: (BlueWall, %)
  - id: E3
    when: (Range, <, 50)
    action: BACKWARD
    then: (Range, >)
    before_past:
      features:
        RedWall: {size: 8000, x: 160, y: 90}
      sensors: {Range: 40}
    after_past:
      features:
        RedWall: {size: 6000.5, x: 160.25, y: 80}
      sensors: {Range: 70.5}
  - id: E4
    when: (Range, >=, 50.5) AND (RedWall, %, 0)
    action: FORWARD
    then: (Range, <) AND (RedWall, >)
  - id: E5
    when: (GreenWall, =, 2400)
    action: FORWARD
    then: (GreenWall, !=)
  - id: E6
    when: (GreenWall, !=, 2400)
    action: BACKWARD
    then: (GreenWall, =)
  - id: E7
    when: (YellowWall, y<, 120)
    action: FORWARD
    then: (YellowWall, y>)
  - id: E8
    when: (YellowWall, y<=, 200) AND (YellowWall, y>=, 120)
    action: BACKWARD
    then: (YellowWall, y<)
  - id: E9
    when: (YellowWall, y=, 100) OR (YellowWall, y!=, 150)
    action: LEFT
    then: (YellowWall, y=) OR (YellowWall, y!=)
  - id: E10
    when: (RedWall, x<, 80) AND (RedWall, x<=, 100)
    action: RIGHT
    then: (RedWall, x<=)
  - id: E11
    when: (RedWall, x=, 160) OR (RedWall, x!=, 20) AND (RedWall, x>=, 10)
    action: LEFT
    then: (RedWall, x=)
  - id: E12
    when: (Range, %, 0)
    action: FORWARD
    then: (Range, ~) OR (Range, <, 30)
  - id: E13
    when: (RedWall, %, 0)
    action: LEFT
    then: (RedWall, x>, 200) AND (RedWall, y=, 70.25)
  - id: E14
    when: NOT (WhiteFloor, !=, 0) AND (WhiteFloor, >=, 1000)
    action: FORWARD
    then: (WhiteFloor, <=)
  - id: E15
    when: (BlueWall, =, 0)
    action: RIGHT
    then: (BlueWall, x=, 5)
  - id: E16
    when: ((BlueWall, %, 0) OR (RedWall, %, 0)) AND NOT (GreenWall, %, 0)
    action: LEFT
    then: (BlueWall, x<=) OR (RedWall, x<)
  - id: E17
    when: NOT (BlueWall, ~, 0) AND (RedWall, %, 0) OR (Range, <, 20)
    action: BACKWARD
    then: NOT (Range, <)
  - id: E18
    when: true
    action: FORWARD
    then: (WhiteFloor, <)
  - id: E19
    when: false
    action: LEFT
    then: true
  - id: E20
    when: NOT ((BlueWall, %, 0) OR NOT ((GreenWall, %, 0) AND NOT ((Range, >, 10) OR (YellowWall, %, 0)))) AND (RedWall, %, 0)
    action: RIGHT
    then: NOT ((BlueWall, x>) AND NOT (GreenWall, >)) OR (RedWall, x<)
  - id: E21
    when: (Range, <, 12345678901234567890) AND (Range, >, 1e-07)
    action: FORWARD
    then: (Range, >, -0.5)
  - id: E22
    when: NOT ((BlueWall, ~, 0) OR (RedWall, ~, 0)) AND (WhiteFloor, %, 0)
    action: FORWARD
    then: (BlueWall, >) OR (Range, <) OR (RedWall, >)
  - id: E23
    when: (BlueWall, %, 0) AND (WhiteFloor, %, 0)
    action: FORWARD
    then: (BlueWall, >) OR NOT (WhiteFloor, ~)
    complement: E24
    before_past:
      features:
        BlueWall: {size: 1500, x: 150, y: 70}
        WhiteFloor: {size: 7000, x: 160, y: 210}
      sensors: {Range: 90}
    after_past:
      features:
        BlueWall: {size: 2100, x: 150, y: 72}
      sensors: {Range: 60}
  - id: E24
    when: (BlueWall, %, 0) AND NOT (WhiteFloor, %, 0)
    action: FORWARD
    then: (BlueWall, <=) AND (WhiteFloor, ~)
    complement: E23
  - id: E25
    when: (GreenWall, %, 0) AND (GreenWall, >, 3000) AND (Range, <, 40)
    action: BACKWARD
    then: (GreenWall, <) OR NOT (Range, >)
    complement: E26
  - id: E26
    when: (GreenWall, %, 0) AND NOT ((GreenWall, >, 3000) AND (Range, <, 40))
    action: BACKWARD
    then: (GreenWall, >=) AND (Range, >)
    complement: E25
  - id: E27
    when: (YellowWall, %, 0) AND NOT (YellowWall, x>, 100) AND (YellowWall, y<, 90)
    action: RIGHT
    then: (YellowWall, x<) OR NOT (YellowWall, y>)
    complement: E28
    explore: true
  - id: E28
    when: (YellowWall, %, 0) AND NOT (NOT (YellowWall, x>, 100) AND (YellowWall, y<, 90))
    action: RIGHT
    then: (YellowWall, x>=) AND (YellowWall, y>)
    complement: E27
  - id: E29
    when: (BlueWall, %, 0)
    action: FORWARD
    then: (WhiteFloor, ~)
    abstract: true
    sources: [E23, E24]
  - id: E30
    when: (GreenWall, %, 0)
    action: BACKWARD
    then: (Range, >)
    abstract: true
    sources: [E25, E26]
  - id: E31
    when: (WhiteFloor, %, 0)
    action: BACKWARD
    then: (WhiteFloor, >=)
    explore: true
  - id: E32
    when: (YellowWall, %, 0)
    action: RIGHT
    then: (YellowWall, y>)
    abstract: true
    sources: [E27, E28]
    explore: true
  - id: E33
    when: (RedWall, %, 0)
    action: LEFT
    then: (BlueWall, %)
    abstract: true
  - id: '1.1'
    when: (Range, %, 0) AND (Range, >, 100)
    action: FORWARD
    then: (Range, <) OR NOT (RedWall, >)
    complement: '1.2'
  - id: '1.2'
    when: (Range, %, 0) AND NOT (Range, >, 100)
    action: FORWARD
    then: (Range, >=) AND (RedWall, >)
    complement: '1.1'
  - id: R-7
    when: (RedWall, y<, 10) OR (RedWall, y>, 50) OR NOT (WhiteFloor, >=, 20000)
    action: BACKWARD
    then: (RedWall, y<) AND (WhiteFloor, %)
