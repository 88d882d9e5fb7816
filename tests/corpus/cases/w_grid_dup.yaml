scenarios: [room.yaml]
grid:
  robot.radius: [0.3]
  robot.radius: [0.4]
