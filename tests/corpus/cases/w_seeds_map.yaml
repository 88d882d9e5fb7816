scenarios: [room.yaml]
seeds: {a: 1}
