#!/usr/bin/env python3
"""Draws scenarios/maps/ward.pgm: a 30 x 14 m hospital ward at 5 cm per
pixel. A 2.4 m corridor along x (y = 6 .. 8.4) with six patient rooms above
it and six below, 1.2 m doors near one end of each room, a cross corridor
(x = 14 .. 16.4) leading down to a lift lobby, and an open nurse station
(x = 15 .. 20, above the corridor) with its counter. Walls are 0.15 m thick.
Run from the repository root; the output is committed."""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from floor_plan import FloorPlan  # noqa: E402

plan = FloorPlan(620, 300, 0.05, (0.5, 0.5))  # 31 x 15 m: a 0.5 m border
T = 0.15
h = T / 2

plan.wall(-T, -T, 30 + T, 14 + T)
plan.free(0, 0, 30, 14)
# the corridor's walls
plan.wall(0, 6 - h, 30, 6 + h)
plan.wall(0, 8.4 - h, 30, 8.4 + h)
# lower rooms, doors 0.6 m in from each room's left wall
lower = [(0, 4.5), (4.5, 9), (9, 14), (16.4, 21), (21, 25.5), (25.5, 30)]
for x0, x1 in lower:
    plan.wall(x0 - h, 0, x0 + h, 6)
    plan.wall(x1 - h, 0, x1 + h, 6)
    plan.free(x0 + 0.6, 6 - T, x0 + 1.8, 6 + T)
# the cross corridor to the lift lobby (y = 0 .. 3, x = 14 .. 16.4)
plan.free(14 + h, 6 - T, 16.4 - h, 6 + T)
# upper rooms, doors 0.6 m in from each room's right wall
upper = [(0, 5), (5, 10), (10, 15), (20, 25), (25, 30)]
for x0, x1 in upper:
    plan.wall(x0 - h, 8.4, x0 + h, 14)
    plan.wall(x1 - h, 8.4, x1 + h, 14)
    plan.free(x1 - 1.8, 8.4 - T, x1 - 0.6, 8.4 + T)
# the nurse station: open to the corridor, a counter inside
plan.free(15 + h, 8.4 - T, 20 - h, 8.4 + T)
plan.wall(16, 9.6, 19, 10.2)

plan.write("scenarios/maps/ward.pgm", "Lookout hospital ward, drawn by scripts/make_ward_map.py")
