# The control for pillars.yaml: the pillared hall with nobody in it. The same map,
# robot, planner settings and variation; what it measures is the cost of
# caution: the time an anticipating planner spends on people who are not
# there.
name: pillars_empty
description: The pillared hall, with nobody in it.

map:
  resolution: 0.05
  walls:
    - segment: {from: [0, 0], to: [16, 0], thickness: 0.2}
    - segment: {from: [0, 9], to: [16, 9], thickness: 0.2}
    - segment: {from: [0, 0], to: [0, 9], thickness: 0.2}
    - segment: {from: [16, 0], to: [16, 9], thickness: 0.2}
    - box: {center: [6, 3], size: [1.0, 1.0]}
    - box: {center: [6, 6], size: [1.0, 1.0]}
    - box: {center: [10, 3], size: [1.0, 1.0]}
    - box: {center: [10, 6], size: [1.0, 1.0]}

robot:
  start: [1.0, 4.5, 0.0]
  goal: [15.0, 4.5]
  radius: 0.34

humans: []

planner:
  profile: cohan-invisible

simulation:
  time_step: 0.01
  control_rate: 10
  time_limit: 60
  seed: 1

# The shadow of a 1 m pillar is narrow: the person's start varies by 0.15 m,
# not 0.3, so that it stays hidden.
variation:
  robot: {start_radius: 0.15, start_yaw_deg: 10}
  humans: {start_radius: 0.15, speed: 0.2, trigger_distance: 0.3, relaxation_time: 0.1, robot_strength: 0.5}
  sensors: {tracker_position_noise_stddev: 0.03, lidar_dropout_probability: 0.01}

render:
  width: 900
  height: 540
  fps: 10
  camera: fit
