# Sudden emergence from a side door: a 2.6 m wide, 20 m long corridor along x
# with a 1.2 m doorway in its upper wall (x = 8 .. 9.2) into a room
# (x = 4 .. 13, y = 2.6 .. 6.6). A human stands in the room just left of the
# doorway, behind the corridor's upper wall and out of the robot's sight. When
# the robot comes near, the human steps out through the doorway, turns right
# and walks away along the corridor's upper half, ahead of the robot: the
# paper's sudden-emergence scenario. How close the robot comes to this human
# is the measure the planner profiles are compared on.
#
# Algorithm 1 puts the invisible human just behind the doorway's left jamb,
# about where the real one stands. In a corridor this narrow the wall passage
# (one invisible human, the lower wall at about its distance) is detected
# about 1 m before the doorway, so cohan-invisible slows to the Pass Through
# speed before the human can be seen.
name: corridor
description: A human steps out of a side door just ahead of the robot.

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

humans:
  - name: emerging
    # 0.7 m above the wall's top face (y = 2.7): hidden from the corridor
    # until the human is in the doorway.
    start: [7.2, 3.4]
    speed: 1.3
    route:
      - [8.6, 3.1]
      - [9.0, 1.8]
      - [19.5, 1.8]
    # fires when the robot's centre is near x = 7.2 - sqrt(2.5^2 - 2.1^2)
    # = 5.84; the human is in the doorway 1.1 s later.
    trigger: {robot_within: 2.5}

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
