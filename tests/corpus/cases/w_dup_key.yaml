scenarios: [room.yaml]
scenarios: [room.yaml]
