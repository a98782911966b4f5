# yaml-language-server: $schema=../../schemas/world.schema.json
# The paper's box (section V) with larger thresholds for what the learner notices: a centroid shift of
# at most 8 px and a size change of at most 5 % are no change (perceptor.noticed_position, noticed_size).
# These thresholds, and 8 px alone, were measured on the end-to-end goal run
# (`python benchmarks/goal_runs.py --world FILE`); neither was adopted, and `box` declares none
# (docs/algorithm.md, *Larger thresholds on the robot*; docs/robot.md).
# tests/test_experiments_run.py reads it as a world that declares both.
# Lengths in inches, angles in degrees; headings counter-clockwise from +x (east).
# The box spans 0 <= x <= 48, 0 <= y <= 48; the north wall is at y = 48.
kind: world
format_version: 1
name: box-noticed
description: >-
  A 4 ft square box with red, blue, green and yellow walls (north, east, south,
  west: clockwise seen from above) and a white floor. The camera loses sight of
  the floor about 6 inches from the wall it faces and the range sensor reads to
  10 inches, as on the paper's SuperBot.
box:
  width: 48.0
  depth: 48.0
  wall_height: 24.0
walls:
  north: [210, 40, 40]    # red
  east: [40, 70, 210]     # blue
  south: [40, 160, 60]    # green
  west: [230, 200, 40]    # yellow
floor: [235, 235, 235]    # white
background: [0, 0, 0]
lighting:
  ambient: 0.6
  diffuse: 0.4
  azimuth: 30.0
  elevation: 55.0
  falloff: 0.004
robot:
  radius: 3.0
  speed: 6.0
  turn_rate: 90.0
  start: random
camera:
  resolution: [320, 240]
  fov: 60.0
  height: 4.0
  pitch: 10.4
range_sensor:
  max_range: 10.0
  resolution: 0.1
physics:
  time_step: 0.016666666666666666
  substeps: 4
perceptor:
  spatial_radius: 6.0
  colour_radius: 14.0
  scale: 2
  match_distance: 0.22
  value_weight: 0.35
  min_area: 300
  size_quantum: 16
  position_quantum: 1
  noticed_position: 8.0
  noticed_size: 0.05
action_sets:
  four:
    - {label: FORWARD, drive: 3.0}
    - {label: BACKWARD, drive: -3.0}
    - {label: LEFT, turn: 30.0}
    - {label: RIGHT, turn: -30.0}
  six:
    - {label: FORWARD, drive: 3.0}
    - {label: BACKWARD, drive: -3.0}
    - {label: LEFTSMALL, turn: 30.0}
    - {label: LEFTLARGE, turn: 45.0}
    - {label: RIGHTSMALL, turn: -30.0}
    - {label: RIGHTLARGE, turn: -45.0}
default_action_set: four
noise:
  actuation:
    drive: 0.03
    turn: 0.03
    drift: 0.5
  image: 2.0
  range: 0.0
  lighting: 0.0
  swapped_actions: []
  mirrored_image: false
goals:
  red-blue: {x: 37.0, y: 37.0, heading: 45.0}
  blue-green: {x: 37.0, y: 11.0, heading: 315.0}
  green-yellow: {x: 11.0, y: 11.0, heading: 225.0}
  yellow-red: {x: 11.0, y: 37.0, heading: 135.0}
goal_tolerance:
  size: 0.7
  position: 48.0
  sensor: 20.0
