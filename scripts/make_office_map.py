#!/usr/bin/env python3
"""Draws scenarios/maps/office.pgm: a 16 x 10 m office floor at 5 cm per
pixel, a 2 m corridor along x with three rooms on each side, each room
joined to the corridor by a 1.2 m door. Black walls (0), white free space (254),
a band of unknown grey (205) outside the outer wall, as map_server writes it.
Run from the repository root; the output is committed."""

RES = 0.05
W, H = 340, 220          # pixels: 17 x 11 m, the floor plus a 0.5 m border
OX, OY = 0.5, 0.5        # the floor's lower-left corner in the image, metres

FREE, WALL, UNKNOWN = 254, 0, 205
img = [[UNKNOWN] * W for _ in range(H)]


def fill(x0, y0, x1, y1, value):
    """Fills floor coordinates [x0, x1] x [y0, y1] (metres; y up)."""
    for py in range(H):
        y = (H - 1 - py + 0.5) * RES - OY
        if not (y0 <= y <= y1):
            continue
        for px in range(W):
            x = (px + 0.5) * RES - OX
            if x0 <= x <= x1:
                img[py][px] = value


T = 0.1  # wall thickness, m
fill(-T, -T, 16 + T, 10 + T, WALL)
fill(0, 0, 16, 10, FREE)
# corridor walls at y = 4 and y = 6, rooms 16/3 m wide on each side
for y in (4.0, 6.0):
    fill(0, y - T / 2, 16, y + T / 2, WALL)
for x in (16 / 3, 32 / 3):
    fill(x - T / 2, 0, x + T / 2, 4, WALL)
    fill(x - T / 2, 6, x + T / 2, 10, WALL)
# doors, 1.2 m wide, centred in each room's corridor wall
for room in range(3):
    cx = (room + 0.5) * 16 / 3
    fill(cx - 0.6, 4 - T, cx + 0.6, 4 + T, FREE)
    fill(cx - 0.6, 6 - T, cx + 0.6, 6 + T, FREE)
# a desk in the lower-left room and a pillar against the corridor's upper wall
fill(1.0, 1.0, 2.2, 1.6, WALL)
fill(9.0, 5.3, 9.4, 6.0, WALL)

with open("scenarios/maps/office.pgm", "wb") as out:
    out.write(b"P5\n# Lookout office floor, drawn by scripts/make_office_map.py\n%d %d\n255\n" % (W, H))
    out.write(bytes(v for row in img for v in row))
