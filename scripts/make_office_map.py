#!/usr/bin/env python3
"""Draws scenarios/maps/office.pgm: a 16 x 10 m office floor at 5 cm per
pixel, a 2 m corridor along x with three rooms on each side, each room
joined to the corridor by a 1.2 m door, and a band of unknown grey outside
the outer wall. Run from the repository root; the output is committed."""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from floor_plan import FloorPlan  # noqa: E402

# 17 x 11 m: the floor plus a 0.5 m border
plan = FloorPlan(340, 220, 0.05, (0.5, 0.5))

T = 0.1  # wall thickness, m
plan.wall(-T, -T, 16 + T, 10 + T)
plan.free(0, 0, 16, 10)
# corridor walls at y = 4 and y = 6, rooms 16/3 m wide on each side
for y in (4.0, 6.0):
    plan.wall(0, y - T / 2, 16, y + T / 2)
for x in (16 / 3, 32 / 3):
    plan.wall(x - T / 2, 0, x + T / 2, 4)
    plan.wall(x - T / 2, 6, x + T / 2, 10)
# doors, 1.2 m wide, centred in each room's corridor wall
for room in range(3):
    cx = (room + 0.5) * 16 / 3
    plan.free(cx - 0.6, 4 - T, cx + 0.6, 4 + T)
    plan.free(cx - 0.6, 6 - T, cx + 0.6, 6 + T)
# a desk in the lower-left room and a pillar against the corridor's upper wall
plan.wall(1.0, 1.0, 2.2, 1.6)
plan.wall(9.0, 5.3, 9.4, 6.0)

plan.write("scenarios/maps/office.pgm", "Lookout office floor, drawn by scripts/make_office_map.py")
