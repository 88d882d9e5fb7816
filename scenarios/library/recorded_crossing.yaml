# Recorded crossing: two people replayed from a recorded track file
# (../tracks/crossing.csv, synthesized in the style of the ETH pedestrian
# annotations; docs/recorded-tracks.md) in a 14 x 7 m hall. The robot drives
# along the hall's middle (y = 3.5) from x = 1.5 to 12.5.
#   - walker walks the length of the hall towards the robot, 0.9-1.3 m to
#     its left, and ignores the robot (pure replay, as recorded): the robot
#     must keep out of its way.
#   - crosser waits by the lower wall, then crosses the hall at t = 6-11 s,
#     in front of the robot; once the robot is within 2 m it stops replaying
#     and walks the rest of its track by the social force, avoiding the
#     robot (a robot that drives on into its way is still touched: simple
#     and smb are, canonically, at 9.1 s).
# It tests the replay (interpolation of 0.4 s rows, playback in time, the
# bodies' contacts) and the switch to the social force on the robot's
# approach; the robot must reach the goal without touching anyone.
name: recorded_crossing
description: Two recorded people, one walking head-on beside the robot's line, one crossing in front of it.

map:
  resolution: 0.05
  walls:
    - segment: {from: [0, 0], to: [14, 0], thickness: 0.2}
    - segment: {from: [0, 7], to: [14, 7], thickness: 0.2}
    - segment: {from: [0, 0], to: [0, 7], thickness: 0.2}
    - segment: {from: [14, 0], to: [14, 7], thickness: 0.2}

robot:
  start: [1.5, 3.5, 0.0]
  goal: [12.5, 3.5]
  radius: 0.34

humans:
  - name: walker
    track: {file: ../tracks/crossing.csv, id: "2"}
  - name: crosser
    speed: 1.1
    track: {file: ../tracks/crossing.csv, id: "1", switch_to_social_force: {within: 2.0}}

planner:
  profile: cohan

simulation:
  time_step: 0.01
  control_rate: 10
  time_limit: 60
  seed: 1

# A recorded person is not moved by start_radius (its track is the record);
# trigger_time plays its track up to 0.5 s earlier or later.
variation:
  robot: {start_radius: 0.15, start_yaw_deg: 10}
  humans: {speed: 0.1, trigger_time: 0.5, relaxation_time: 0.1, robot_strength: 0.5}
  sensors: {tracker_position_noise_stddev: 0.03, lidar_dropout_probability: 0.01}

render:
  width: 1200
  height: 600
  fps: 10
  camera: fit
