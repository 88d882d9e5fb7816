name: room
map:
  resolution: 0.05
  walls:
    - box: {center: [2, -0.1], size: [4.4, 0.2]}
    - box: {center: [2, 3.1], size: [4.4, 0.2]}
    - box: {center: [-0.1, 1.5], size: [0.2, 3]}
    - box: {center: [4.1, 1.5], size: [0.2, 3]}
robot:
  start: [0.8, 1.5, 0]
  goal: [3.2, 1.5]
humans:
  - name: a
    track: {file: tr_with_route.csv}
    route: [[2.0, 2.4]]
