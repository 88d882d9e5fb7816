image: FREE
? [a]
: 1
resolution: 1e-300
origin: [0, 0, 0]
