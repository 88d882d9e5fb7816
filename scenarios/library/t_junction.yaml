# T-junction: a 2.4 m corridor along x (y = 0 .. 2.4, x = 0 .. 20) with a 2 m side
# corridor going up from it (x = 7 .. 9). The robot goes straight along the
# main corridor. A person comes down the side corridor, out of the robot's
# sight behind the junction's left corner (7, 2.4), and turns right into the
# main corridor, crossing the robot's lane diagonally and walking on ahead of
# it, past the robot's goal to the corridor's end. The corner is the only cue: no door, no wall end facing a wall.
name: t_junction
description: A person comes out of a side corridor and crosses ahead of the robot.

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

humans:
  - name: merging
    # close to the side corridor's left wall, so that the robot cannot see
    # up the side corridor past the person before the person is out
    start: [7.4, 8.0]
    speed: 1.3
    route:
      - [7.4, 2.9]
      - [9.5, 0.8]
      - [19.5, 0.8]
    # 5.1 m (3.9 s) down the side corridor while the robot covers about 2.4 m
    # from x = 3: it is near x = 5.4 when the person reaches the junction.
    trigger: {robot_crosses: [[3.0, 0.1], [3.0, 2.3]]}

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
