# Blind L-corner, head-on: a 2 m corridor runs along x (y = 0 .. 2) and turns
# left into a 2 m corridor up along y (x = 8 .. 10). The inner corner at
# (8, 2) hides the upper leg from the robot until it is almost there. The
# robot turns the corner towards the far end of the upper leg; a person walks
# down that leg and round the corner the other way, head-on. Nothing here is a
# door or a wall passage: only anticipating the corner itself (the invisible
# human Algorithm 1 places behind it) can slow the robot before the person
# comes into view, about 2-3 m away.
name: l_corner
description: A person comes head-on round a blind L-corner.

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

humans:
  - name: oncoming
    start: [9.0, 9.0]
    speed: 1.3
    # round the inner corner tightly, as people do, but clear of it: the
    # wall's outer corner is at (8.1, 1.9), the turn point 0.64 m from it,
    # 0.34 m more than her radius (a leg cutting the corner would hold her
    # against the wall)
    route:
      - [8.7, 2.7]
      - [8.55, 1.45]
      - [0.8, 1.1]
    # the person is round the corner about when the robot gets there: it
    # walks 6.3 m (4.8 s) to the corner while the robot, at about 0.6 m/s,
    # covers the 2.7 m from x = 4.2 to the corner's mouth.
    trigger: {robot_crosses: [[4.2, 0.1], [4.2, 1.9]]}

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
