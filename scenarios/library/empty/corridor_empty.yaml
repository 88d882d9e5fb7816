# The control for corridor.yaml: the side-door corridor with nobody in it. The same map,
# robot, planner settings and variation; what it measures is the cost of
# caution: the time an anticipating planner spends on people who are not
# there.
name: corridor_empty
description: The side-door corridor, with nobody in it.

map:
  resolution: 0.05
  walls:
    - segment: {from: [0, 0], to: [20, 0], thickness: 0.2}
    - segment: {from: [0, 0], to: [0, 2.6], thickness: 0.2}
    - segment: {from: [20, 0], to: [20, 2.6], thickness: 0.2}
    # upper wall, broken by the doorway
    - segment: {from: [0, 2.6], to: [8, 2.6], thickness: 0.2}
    - segment: {from: [9.2, 2.6], to: [20, 2.6], thickness: 0.2}
    # the room behind it
    - segment: {from: [4, 2.6], to: [4, 6.6], thickness: 0.2}
    - segment: {from: [4, 6.6], to: [13, 6.6], thickness: 0.2}
    - segment: {from: [13, 6.6], to: [13, 2.6], thickness: 0.2}

robot:
  start: [1.0, 1.3, 0.0]
  goal: [15.0, 1.3]
  radius: 0.34

humans: []

perception:
  # A wall passage (one invisible human, a wall opposite at about its
  # distance) counts only within 2 m, the door rule's longest side. The paper
  # sets no limit; without one this corridor reads as a passage from x = 3.3,
  # 4.7 m before the doorway, and cohan-invisible crawls the whole way there.
  passages: {wall_max_distance: 2.0}

planner:
  profile: simple

simulation:
  time_step: 0.01
  control_rate: 10
  time_limit: 60
  seed: 1

# How runs vary with --seed (README, "What the seed drives"); `variation:
# none`, or `lookout run --canonical`, runs the scene exactly as written.
# The human's start disc is small enough (0.2 m) that the human stays behind
# the wall, out of sight, until the doorway.
variation:
  robot: {start_radius: 0.1, start_yaw_deg: 5}
  humans: {start_radius: 0.2, speed: 0.2, trigger_distance: 0.25, relaxation_time: 0.1, robot_strength: 0.5}
  sensors: {tracker_position_noise_stddev: 0.03, lidar_dropout_probability: 0.01}

render:
  width: 1200
  height: 420
  fps: 10
  camera: fit
