# Head-on doorway: door.yaml's two 6 x 6 m rooms and 1.2 m doorway (x = 6,
# y = 2.4 .. 3.6). The robot crosses from the left room to the right one; a
# person waiting in the right room beside the doorway, behind the dividing
# wall, walks through the doorway towards the robot when the robot is about
# 2.2 m from it. The robot must give way (slow, stop or back off) and not meet
# the person in the doorway.
name: doorway
description: A person comes through a doorway head-on towards the robot.

map:
  resolution: 0.05
  walls:
    - segment: {from: [0, 0], to: [12, 0], thickness: 0.2}
    - segment: {from: [0, 6], to: [12, 6], thickness: 0.2}
    - segment: {from: [0, 0], to: [0, 6], thickness: 0.2}
    - segment: {from: [12, 0], to: [12, 6], thickness: 0.2}
    - segment: {from: [6, 0], to: [6, 2.4], thickness: 0.2}
    - segment: {from: [6, 3.6], to: [6, 6], thickness: 0.2}

robot:
  start: [1.5, 3.0, 0.0]
  goal: [10.5, 3.0]
  radius: 0.34

humans:
  - name: oncoming
    # behind the wall's upper part, out of sight through the doorway
    start: [6.8, 4.4]
    speed: 1.2
    route:
      - [6.6, 3.1]
      - [4.5, 2.6]
      - [1.0, 1.0]
    trigger: {robot_crosses: [[3.8, 0.2], [3.8, 5.8]]}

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
  width: 800
  height: 480
  fps: 10
  camera: fit
