# The control for ward.yaml: the hospital ward with nobody in it. The same map,
# robot, planner settings and variation; what it measures is the cost of
# caution: the time an anticipating planner spends on people who are not
# there.
name: ward_empty
description: The hospital ward, with nobody in it.

map:
  file: ../../maps/ward.yaml

robot:
  start: [6.5, 3.0, 1.5708]
  goal: [28.0, 11.5]
  radius: 0.34

humans: []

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
