# A corridor with three doors on each side: 2.4 m wide, 24 m long along x,
# 1 m doors into 3 m deep rooms, upper doors at x = 5, 11, 17 and lower ones
# at x = 8, 14, 20 (centres). One person steps out of the middle upper door
# and crosses to the room opposite, just ahead of the robot; another leaves
# the last lower room and walks towards the robot along the corridor. The
# other four doors hide nobody: anticipating them all costs time for nothing,
# which is what the empty control (side_doors_empty.yaml) measures.
name: side_doors
description: Three doors on each side of a corridor; two of them hide a person.

map:
  resolution: 0.05
  walls:
    - segment: {from: [0, 0], to: [0, 2.4], thickness: 0.2}
    - segment: {from: [24, -3], to: [24, 5.4], thickness: 0.2}
    # upper corridor wall with doors at x = 4.5 .. 5.5, 10.5 .. 11.5, 16.5 .. 17.5
    - segment: {from: [0, 2.4], to: [4.5, 2.4], thickness: 0.2}
    - segment: {from: [5.5, 2.4], to: [10.5, 2.4], thickness: 0.2}
    - segment: {from: [11.5, 2.4], to: [16.5, 2.4], thickness: 0.2}
    - segment: {from: [17.5, 2.4], to: [24, 2.4], thickness: 0.2}
    # upper rooms (y = 2.4 .. 5.4), walls between them at x = 8 and 14
    - segment: {from: [2, 2.4], to: [2, 5.4], thickness: 0.2}
    - segment: {from: [2, 5.4], to: [24, 5.4], thickness: 0.2}
    - segment: {from: [8, 2.4], to: [8, 5.4], thickness: 0.2}
    - segment: {from: [14, 2.4], to: [14, 5.4], thickness: 0.2}
    # lower corridor wall with doors at x = 7.5 .. 8.5, 13.5 .. 14.5, 19.5 .. 20.5
    - segment: {from: [0, 0], to: [7.5, 0], thickness: 0.2}
    - segment: {from: [8.5, 0], to: [13.5, 0], thickness: 0.2}
    - segment: {from: [14.5, 0], to: [19.5, 0], thickness: 0.2}
    - segment: {from: [20.5, 0], to: [24, 0], thickness: 0.2}
    # lower rooms (y = -3 .. 0), walls between them at x = 11 and 17
    - segment: {from: [5, 0], to: [5, -3], thickness: 0.2}
    - segment: {from: [5, -3], to: [24, -3], thickness: 0.2}
    - segment: {from: [11, 0], to: [11, -3], thickness: 0.2}
    - segment: {from: [17, 0], to: [17, -3], thickness: 0.2}

robot:
  start: [1.0, 1.2, 0.0]
  goal: [23.0, 1.2]
  radius: 0.34

humans:
  - name: crossing
    # behind the upper wall, left of the middle upper door
    start: [10.0, 3.2]
    speed: 1.2
    route:
      - [11.0, 2.7]
      - [13.8, 0.4]
      - [14.0, -1.5]
    trigger: {robot_within: 3.0}
  - name: oncoming
    # behind the lower wall, left of the last lower door
    start: [19.0, -0.8]
    speed: 1.2
    route:
      - [19.9, -0.3]
      - [19.6, 1.6]
      - [1.0, 1.6]
    trigger: {robot_within: 3.0}

planner:
  profile: cohan-invisible

simulation:
  time_step: 0.01
  control_rate: 10
  time_limit: 90
  seed: 1

variation:
  robot: {start_radius: 0.15, start_yaw_deg: 10}
  humans: {start_radius: 0.3, speed: 0.2, trigger_distance: 0.3, relaxation_time: 0.1, robot_strength: 0.5}
  sensors: {tracker_position_noise_stddev: 0.03, lidar_dropout_probability: 0.01}

render:
  width: 1200
  height: 480
  fps: 10
  camera: fit
