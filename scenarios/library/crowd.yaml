# A small crowd in a 14 x 10 m hall: eight people cross the hall in both
# directions, two of them towards the robot along its line, while the robot
# crosses from left to right. Nobody is hidden; what this scene tests is the
# planner with many people in view at once (its cycle time, and not freezing
# among them).
name: crowd
description: Eight people cross a hall around the robot.

map:
  resolution: 0.05
  walls:
    - segment: {from: [0, 0], to: [14, 0], thickness: 0.2}
    - segment: {from: [0, 10], to: [14, 10], thickness: 0.2}
    - segment: {from: [0, 0], to: [0, 10], thickness: 0.2}
    - segment: {from: [14, 0], to: [14, 10], thickness: 0.2}

robot:
  start: [1.0, 5.0, 0.0]
  goal: [13.0, 5.0]
  radius: 0.34

humans:
  - {name: down_1, start: [4.0, 9.0], speed: 1.1, route: [[4.5, 1.0]]}
  - {name: up_1, start: [6.0, 1.0], speed: 1.2, route: [[5.5, 9.0]], trigger: {at_time: 1.0}}
  - {name: down_2, start: [8.0, 9.0], speed: 1.0, route: [[8.5, 1.0]], trigger: {at_time: 4.0}}
  - {name: up_2, start: [10.0, 1.0], speed: 1.3, route: [[9.0, 9.0]], trigger: {at_time: 3.0}}
  - {name: oncoming_1, start: [13.0, 5.6], speed: 1.0, route: [[1.0, 5.4]], trigger: {at_time: 2.0}}
  - {name: oncoming_2, start: [13.0, 4.2], speed: 0.8, route: [[1.0, 4.6]], trigger: {at_time: 6.0}}
  - {name: diagonal_1, start: [12.0, 9.0], speed: 1.2, route: [[2.0, 1.0]], trigger: {at_time: 5.0}}
  - {name: diagonal_2, start: [12.0, 1.0], speed: 1.2, route: [[3.0, 9.0]], trigger: {at_time: 8.0}}

planner:
  profile: cohan-invisible

simulation:
  time_step: 0.01
  control_rate: 10
  time_limit: 60
  seed: 1

variation:
  robot: {start_radius: 0.15, start_yaw_deg: 10}
  humans: {start_radius: 0.3, speed: 0.2, trigger_distance: 0.3, relaxation_time: 0.1, robot_strength: 0.5}
  sensors: {tracker_position_noise_stddev: 0.03, lidar_dropout_probability: 0.01}

render:
  width: 840
  height: 600
  fps: 10
  camera: fit
