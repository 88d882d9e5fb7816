# Office floor from a ROS map file (scenarios/maps/office.yaml, drawn by
# scripts/make_office_map.py): a 2 m corridor along x with three rooms on each
# side, 1.2 m doors. The robot leaves the lower-left room, follows the corridor
# and enters the upper-right room. One human walks the corridor ahead of it
# into the lower-right room; another steps out of the lower-middle room when
# the robot comes near and crosses the corridor into the room opposite.
name: office
description: Room to room across an office corridor, from a ROS map file.

map:
  file: ../maps/office.yaml

robot:
  start: [3.5, 2.0, 1.5708]
  goal: [13.3, 8.0]
  radius: 0.34

humans:
  - name: walker
    start: [1.0, 5.0]
    route:
      - [13.3, 5.0]
      - {at: [13.3, 2.0], wait: 2.0}
      - [14.5, 1.0]
  - name: crossing
    start: [8.0, 2.0]
    route:
      - [8.0, 5.0]
      - [8.0, 8.5]
    trigger: {robot_within: 4.0}

planner:
  profile: simple

simulation:
  time_step: 0.01
  control_rate: 10
  time_limit: 90
  seed: 1

# How runs vary with --seed (README, "What the seed drives"); `variation:
# none`, or `lookout run --canonical`, runs the scene exactly as written.
variation:
  robot: {start_radius: 0.15, start_yaw_deg: 10}
  humans: {start_radius: 0.3, speed: 0.2, trigger_distance: 0.4, trigger_time: 1.0, relaxation_time: 0.1,
           robot_strength: 0.5}
  sensors: {tracker_position_noise_stddev: 0.03, lidar_dropout_probability: 0.01}

render:
  width: 960
  height: 640
  fps: 10
  camera: fit
