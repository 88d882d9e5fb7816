# Corridor with a side opening: a 3 m wide, 16 m long corridor along x, and a
# 1.2 m wide side corridor opening on its upper wall at x = 8 .. 9.2. A human
# waits in the side corridor, out of the robot's sight, steps out when the
# robot comes near, and crosses the corridor ahead of it towards the far lower
# side: the paper's sudden-emergence scenario. How close the robot comes to
# this human is the measure the planner profiles are compared on.
name: corridor
description: A human steps out of a side opening and crosses ahead of the robot.

map:
  resolution: 0.05
  walls:
    - segment: {from: [0, 0], to: [16, 0], thickness: 0.2}
    - segment: {from: [0, 0], to: [0, 3], thickness: 0.2}
    - segment: {from: [16, 0], to: [16, 3], thickness: 0.2}
    # upper wall, broken by the side opening
    - segment: {from: [0, 3], to: [8, 3], thickness: 0.2}
    - segment: {from: [9.2, 3], to: [16, 3], thickness: 0.2}
    # the side corridor
    - segment: {from: [8, 3], to: [8, 7], thickness: 0.2}
    - segment: {from: [9.2, 3], to: [9.2, 7], thickness: 0.2}
    - segment: {from: [8, 7], to: [9.2, 7], thickness: 0.2}

robot:
  start: [1.0, 1.5, 0.0]
  goal: [15.0, 1.5]
  radius: 0.34

humans:
  - name: emerging
    start: [8.6, 5.5]
    speed: 1.3
    route:
      - [8.6, 2.0]
      - [10.0, 0.7]
    # fires when the robot is near x = 5.95 (distance sqrt(2.65^2 + 4^2) = 4.8)
    trigger: {robot_within: 4.8}

perception:
  # A wall passage (one invisible human, a wall opposite at about its
  # distance) counts only within 2 m, the door rule's longest side: the paper
  # sets no limit, and the 3 m corridor would read as a passage from 4.5 m off,
  # switching cohan-invisible to Pass Through long before the opening.
  passages: {wall_max_distance: 2.0}

planner:
  profile: simple

simulation:
  time_step: 0.01
  control_rate: 10
  time_limit: 60
  seed: 1

render:
  width: 960
  height: 480
  fps: 10
  camera: fit
