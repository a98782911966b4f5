# An infinite number: YAML reads -.inf, a world refuses it.
kind: world
name: tiny
box: {width: 48.0, depth: 48.0, wall_height: 24.0}
walls:
  north: [210, 40, 40]
  east: [40, 70, 210]
  south: [40, 160, 60]
  west: [230, 200, 40]
floor: [235, 235, 235]
action_sets:
  two:
    - {label: FORWARD, drive: 3.0}
    - {label: LEFT, turn: -.inf}
default_action_set: two
