scenarios: [room.yaml
