# The control for l_corner.yaml: the blind L-corner with nobody in it. The same map,
# robot, planner settings and variation; what it measures is the cost of
# caution: the time an anticipating planner spends on people who are not
# there.
name: l_corner_empty
description: The blind L-corner, with nobody in it.

map:
  resolution: 0.05
  walls:
    - segment: {from: [0, 0], to: [10, 0], thickness: 0.2}
    - segment: {from: [10, 0], to: [10, 12], thickness: 0.2}
    - segment: {from: [8, 12], to: [10, 12], thickness: 0.2}
    - segment: {from: [0, 0], to: [0, 2], thickness: 0.2}
    # the inner walls, meeting at the blind corner (8, 2)
    - segment: {from: [0, 2], to: [8, 2], thickness: 0.2}
    - segment: {from: [8, 2], to: [8, 12], thickness: 0.2}

robot:
  start: [1.0, 1.0, 0.0]
  goal: [9.0, 10.5]
  radius: 0.34

humans: []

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
  height: 800
  fps: 10
  camera: fit
