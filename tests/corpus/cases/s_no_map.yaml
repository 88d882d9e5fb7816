robot:
  start: [0.8, 1.5, 0]
  goal: [3.2, 1.5]
humans:
  - name: a
    start: [2.0, 0.6]
    route: [[2.0, 2.4]]
