# A person leaves a room into a corridor and turns towards the robot:
# corridor.yaml's corridor and side room (doorway x = 8 .. 9.2 in the upper
# wall) and the person waiting left of the doorway, behind the upper wall;
# once out, the person walks back along the corridor head-on towards the
# robot instead of away from it.
name: room_exit
description: A person steps out of a side room and walks towards the robot.

map:
  resolution: 0.05
  walls:
    - segment: {from: [0, 0], to: [20, 0], thickness: 0.2}
    - segment: {from: [0, 0], to: [0, 2.6], thickness: 0.2}
    - segment: {from: [20, 0], to: [20, 2.6], thickness: 0.2}
    - segment: {from: [0, 2.6], to: [8, 2.6], thickness: 0.2}
    - segment: {from: [9.2, 2.6], to: [20, 2.6], thickness: 0.2}
    - segment: {from: [4, 2.6], to: [4, 6.6], thickness: 0.2}
    - segment: {from: [4, 6.6], to: [13, 6.6], thickness: 0.2}
    - segment: {from: [13, 6.6], to: [13, 2.6], thickness: 0.2}

robot:
  start: [1.0, 1.3, 0.0]
  goal: [15.0, 1.3]
  radius: 0.34

humans:
  - name: leaving
    start: [7.2, 3.4]
    speed: 1.2
    route:
      - [8.6, 3.1]
      - [8.4, 1.8]
      - [0.6, 1.8]
    trigger: {robot_within: 2.5}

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
  width: 1000
  height: 400
  fps: 10
  camera: fit
