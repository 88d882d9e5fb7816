# Door crossing: two 6 x 6 m rooms joined by a 1.2 m doorway in the wall at
# x = 6. The robot crosses from the left room to the right one; a human in the
# right room walks across, passing in front of the doorway just as the robot
# gets there. Units: metres, seconds, radians.
name: door
description: Two rooms joined by a 1.2 m doorway; a human crosses the far room.

map:
  resolution: 0.05
  walls:
    # outer walls
    - segment: {from: [0, 0], to: [12, 0], thickness: 0.2}
    - segment: {from: [0, 6], to: [12, 6], thickness: 0.2}
    - segment: {from: [0, 0], to: [0, 6], thickness: 0.2}
    - segment: {from: [12, 0], to: [12, 6], thickness: 0.2}
    # the dividing wall, with the doorway from y = 2.4 to y = 3.6
    - segment: {from: [6, 0], to: [6, 2.4], thickness: 0.2}
    - segment: {from: [6, 3.6], to: [6, 6], thickness: 0.2}

robot:
  start: [1.5, 3.0, 0.0]
  goal: [10.5, 3.0]
  goal_tolerance: 0.3
  radius: 0.34

humans:
  - name: crossing
    start: [8.0, 5.2]
    speed: 1.3
    route:
      - [8.0, 0.8]
      - {at: [10.8, 0.8], wait: 1.0}
    # starts walking once the robot is 1.5 m from the doorway
    trigger: {robot_crosses: [[4.5, 0.2], [4.5, 5.8]]}

planner:
  profile: simple

simulation:
  time_step: 0.01
  control_rate: 10
  time_limit: 60
  seed: 1

# How runs vary with --seed (README, "What the seed drives"); `variation:
# none`, or `lookout run --canonical`, runs the scene exactly as written.
variation:
  robot: {start_radius: 0.15, start_yaw_deg: 10}
  humans: {start_radius: 0.3, speed: 0.2, trigger_distance: 0.3, relaxation_time: 0.1, robot_strength: 0.5}
  sensors: {tracker_position_noise_stddev: 0.03, lidar_dropout_probability: 0.01}

render:
  width: 800
  height: 480
  fps: 10
  camera: fit
