scenarios: [room.yaml]
? [a]
: 1
