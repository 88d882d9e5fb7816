# The benchmark run on a real building: ../shared/maps/hospital_section.yaml
# (1086 x 443 cells of 3.75 cm), one robot and no people, along the long
# corridor end to end (38.9 m, the planner_global_bench's "corridor" plan).
# The same map and laser as the Stage peer (bench/peers/).
name: hospital
description: One robot along the hospital section's corridor, nobody else.

map:
  file: ../../../shared/maps/hospital_section.yaml

robot:
  start: [1.5, 11.0, 0.0]
  goal: [40.0, 11.0]
  radius: 0.34

humans: []

planner:
  profile: simple

simulation:
  time_step: 0.01
  control_rate: 10
  time_limit: 200
  seed: 1
