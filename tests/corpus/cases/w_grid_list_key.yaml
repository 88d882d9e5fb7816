scenarios: [room.yaml]
grid:
  ? [a]
  : [1]
