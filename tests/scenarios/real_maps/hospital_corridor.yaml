# Issue 11's real building: the main corridor of ../shared/maps/hospital_section
# (Stage's floor plan, GPL-2.0: test data only, never one of the project's
# own scenarios), 1.9 m wide (y = 10.21 .. 12.12) with a door every few
# metres on both sides and a cross corridor at x = 24. The robot goes end to
# end, 38 m; one person paces in the corridor between x = 21 and 23.3 for the
# whole run, so the robot meets her head-on, with her back turned or turning.
# The issue's goal: every band profile reaches the goal within 1.5 times the
# time `simple` needs, without touching her or a wall.
name: hospital_corridor
description: The hospital section's main corridor end to end, one person pacing in it.

map:
  file: ../../../../shared/maps/hospital_section.yaml

robot:
  start: [1.5, 11.3, 0.0]
  goal: [39.5, 11.3]
  radius: 0.34

humans:
  - name: pacing
    start: [21.0, 11.2]
    speed: 1.0
    route:
      - [23.3, 11.2]
      - [21.0, 11.2]
    loop: true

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
