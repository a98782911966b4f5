# A colour channel above 255.
kind: world
name: tiny
box: {width: 48.0, depth: 48.0, wall_height: 24.0}
walls:
  north: [210, 40, 40]
  east: [40, 70, 300]
  south: [40, 160, 60]
  west: [230, 200, 40]
floor: [235, 235, 235]
action_sets:
  two:
    - {label: FORWARD, drive: 3.0}
    - {label: LEFT, turn: 30.0}
default_action_set: two
