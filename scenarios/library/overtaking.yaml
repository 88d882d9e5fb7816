# A person overtakes the robot from behind in a 3 m corridor: the person
# starts 2 m behind the robot, in the lidar's blind sector (the scan covers
# 270 degrees), walks at 1.5 m/s and passes on the robot's left. The robot
# first sees the person beside it, not ahead.
name: overtaking
description: A faster person comes from behind and passes the robot.

map:
  resolution: 0.05
  walls:
    - segment: {from: [0, 0], to: [22, 0], thickness: 0.2}
    - segment: {from: [0, 3], to: [22, 3], thickness: 0.2}
    - segment: {from: [0, 0], to: [0, 3], thickness: 0.2}
    - segment: {from: [22, 0], to: [22, 3], thickness: 0.2}

robot:
  start: [3.0, 1.3, 0.0]
  goal: [20.0, 1.3]
  radius: 0.34

humans:
  - name: overtaker
    start: [0.8, 1.4]
    speed: 1.5
    route:
      - [6.0, 2.2]
      - [21.2, 2.2]
    trigger: {at_time: 3.0}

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
  height: 300
  fps: 10
  camera: fit
