# A hospital ward from a ROS map file (scenarios/maps/ward.yaml, drawn by
# scripts/make_ward_map.py): a 2.4 m corridor along x (y = 6 .. 8.4) with
# patient rooms on both sides, a cross corridor down to the lifts at
# x = 14 .. 16.4 and an open nurse station above the corridor at x = 15 .. 20.
# The robot leaves the second lower room, follows the corridor and enters the
# last upper room. A nurse steps out of the second upper room just as the
# robot passes its door; a visitor comes up from the lifts and turns into the
# corridor ahead of the robot; a patient walks slowly down the corridor
# towards it.
name: ward
description: Room to room along a hospital ward's corridor, three people on the way.

map:
  file: ../maps/ward.yaml

robot:
  start: [6.5, 3.0, 1.5708]
  goal: [28.0, 11.5]
  radius: 0.34

humans:
  - name: nurse
    # in the second upper room, behind the corridor wall left of its door
    # (x = 8.2 .. 9.4)
    start: [7.6, 9.1]
    speed: 1.2
    route:
      - [8.8, 8.8]
      - [8.4, 7.0]
      - [1.2, 6.8]
      - [1.2, 4.0]
    trigger: {robot_crosses: [[6.2, 6.1], [6.2, 8.3]]}
  - name: visitor
    # close to the cross corridor's left wall, hidden by the corner (14, 6)
    start: [14.5, 1.5]
    speed: 1.3
    route:
      - [14.6, 5.6]
      - [17.5, 6.9]
      - [29.0, 6.9]
    # 4.2 m up the cross corridor (3.2 s) while the robot covers about 1.9 m:
    # it is 2-3 m from the junction when the visitor turns into the corridor.
    trigger: {robot_crosses: [[10.0, 6.1], [10.0, 8.3]]}
  - name: patient
    start: [27.0, 7.8]
    speed: 0.7
    route:
      - [2.0, 7.8]
    trigger: {at_time: 8.0}

planner:
  profile: cohan-invisible

simulation:
  time_step: 0.01
  control_rate: 10
  time_limit: 120
  seed: 1

variation:
  robot: {start_radius: 0.15, start_yaw_deg: 10}
  humans: {start_radius: 0.3, speed: 0.2, trigger_distance: 0.3, relaxation_time: 0.1, robot_strength: 0.5}
  sensors: {tracker_position_noise_stddev: 0.03, lidar_dropout_probability: 0.01}

render:
  width: 1200
  height: 600
  fps: 10
  camera: fit
