# Corridor with a side opening: a 3 m wide, 16 m long corridor along x, and a
# 1.2 m wide side corridor opening on its upper wall at x = 8 .. 9.2. A human
# waits in the side corridor, out of the robot's sight, steps out when the
# robot comes near, and walks back along the corridor towards the robot's
# start: the paper's sudden-emergence scenario.
name: corridor
description: A human steps out of a side opening as the robot passes.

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
      - [8.6, 2.4]
      - [1.0, 2.4]
    # fires when the robot is near x = 4.8 (distance sqrt(3.8^2 + 4^2) = 5.5)
    trigger: {robot_within: 5.5}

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
