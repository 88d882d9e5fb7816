# The control for doorway.yaml: the two rooms joined by a doorway with nobody in it. The same map,
# robot, planner settings and variation; what it measures is the cost of
# caution: the time an anticipating planner spends on people who are not
# there.
name: doorway_empty
description: The two rooms joined by a doorway, with nobody in it.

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
  height: 480
  fps: 10
  camera: fit
