scenarios: [room.yaml]
grid:
  robot.radius: []
