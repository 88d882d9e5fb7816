# A pillared hall, 16 x 9 m, with two rows of 1 m square pillars at
# y = 3 and y = 6 (x = 6 and 10) and the robot's lane between them. A person
# waits behind the upper right pillar and steps down across the lane when the
# robot comes within 2.3 m; another crosses upwards in the open further on,
# visible all the way (the control inside the scene).
name: pillars
description: A person steps out from behind a pillar across the robot's lane.

map:
  resolution: 0.05
  walls:
    - segment: {from: [0, 0], to: [16, 0], thickness: 0.2}
    - segment: {from: [0, 9], to: [16, 9], thickness: 0.2}
    - segment: {from: [0, 0], to: [0, 9], thickness: 0.2}
    - segment: {from: [16, 0], to: [16, 9], thickness: 0.2}
    - box: {center: [6, 3], size: [1.0, 1.0]}
    - box: {center: [6, 6], size: [1.0, 1.0]}
    - box: {center: [10, 3], size: [1.0, 1.0]}
    - box: {center: [10, 6], size: [1.0, 1.0]}

robot:
  start: [1.0, 4.5, 0.0]
  goal: [15.0, 4.5]
  radius: 0.34

humans:
  - name: behind_pillar
    # just right of the pillar at (10, 6): hidden from the lane to its left
    start: [11.0, 6.2]
    speed: 1.2
    route:
      - [11.0, 4.5]
      - [11.2, 0.8]
    trigger: {robot_within: 2.3}
  - name: in_the_open
    start: [13.5, 1.0]
    speed: 1.0
    route:
      - [13.5, 8.0]
    trigger: {robot_within: 5.0}

planner:
  profile: cohan-invisible

simulation:
  time_step: 0.01
  control_rate: 10
  time_limit: 60
  seed: 1

# The shadow of a 1 m pillar is narrow: the person's start varies by 0.15 m,
# not 0.3, so that it stays hidden.
variation:
  robot: {start_radius: 0.15, start_yaw_deg: 10}
  humans: {start_radius: 0.15, speed: 0.2, trigger_distance: 0.3, relaxation_time: 0.1, robot_strength: 0.5}
  sensors: {tracker_position_noise_stddev: 0.03, lidar_dropout_probability: 0.01}

render:
  width: 900
  height: 540
  fps: 10
  camera: fit
