# The control for hospital_corridor.yaml: the same corridor with nobody in it
# (the cost of caution: the time an anticipating planner spends on people
# who are not there).
name: hospital_corridor_empty
description: The hospital section's main corridor end to end, nobody in it.

map:
  file: ../../../../shared/maps/hospital_section.yaml

robot:
  start: [1.5, 11.3, 0.0]
  goal: [39.5, 11.3]
  radius: 0.34

humans: []

planner:
  profile: cohan-invisible

simulation:
  time_step: 0.01
  control_rate: 10
  time_limit: 200
  seed: 1

variation:
  robot: {start_radius: 0.15, start_yaw_deg: 10}
  humans: {start_radius: 0.3, speed: 0.2, relaxation_time: 0.1, robot_strength: 0.5}
  sensors: {tracker_position_noise_stddev: 0.03, lidar_dropout_probability: 0.01}
