scenarios: [room.yaml]
seed: 3
