# A world without walls.
kind: world
name: tiny
box: {width: 48.0, depth: 48.0, wall_height: 24.0}
floor: [235, 235, 235]
action_sets:
  two:
    - {label: FORWARD, drive: 3.0}
    - {label: LEFT, turn: 30.0}
default_action_set: two
