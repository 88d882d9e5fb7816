# The control for t_junction.yaml: the T-junction with nobody in it. The same map,
# robot, planner settings and variation; what it measures is the cost of
# caution: the time an anticipating planner spends on people who are not
# there.
name: t_junction_empty
description: The T-junction, with nobody in it.

map:
  resolution: 0.05
  walls:
    - segment: {from: [0, 0], to: [20, 0], thickness: 0.2}
    - segment: {from: [0, 0], to: [0, 2.4], thickness: 0.2}
    - segment: {from: [20, 0], to: [20, 2.4], thickness: 0.2}
    # the main corridor's upper wall, broken by the side corridor
    - segment: {from: [0, 2.4], to: [7, 2.4], thickness: 0.2}
    - segment: {from: [9, 2.4], to: [20, 2.4], thickness: 0.2}
    - segment: {from: [7, 2.4], to: [7, 10], thickness: 0.2}
    - segment: {from: [9, 2.4], to: [9, 10], thickness: 0.2}
    - segment: {from: [7, 10], to: [9, 10], thickness: 0.2}

robot:
  start: [1.0, 1.2, 0.0]
  goal: [15.0, 1.2]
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
  height: 560
  fps: 10
  camera: fit
