"""A floor plan drawn as rectangles onto a ROS map image (PGM, as map_server
writes it: black walls 0, white free space 254, unknown grey 205). Used by the
scripts that draw the maps of scenarios/maps/; run them from the repository
root, the outputs are committed; with --check a script compares what it
draws with the committed file instead (exit 1 when they differ), which a
CTest runs."""

import sys


class FloorPlan:
    FREE, WALL, UNKNOWN = 254, 0, 205

    def __init__(self, width_px, height_px, resolution, origin):
        """origin: where the floor's (0, 0) lies in the image, metres from
        its lower-left corner (the map YAML's origin is minus this)."""
        self.w, self.h, self.res = width_px, height_px, resolution
        self.ox, self.oy = origin
        self.img = [[self.UNKNOWN] * width_px for _ in range(height_px)]

    def fill(self, x0, y0, x1, y1, value):
        """Fills floor coordinates [x0, x1] x [y0, y1] (metres, y up): every
        pixel whose centre lies inside."""
        for py in range(self.h):
            y = (self.h - 1 - py + 0.5) * self.res - self.oy
            if not (y0 <= y <= y1):
                continue
            for px in range(self.w):
                x = (px + 0.5) * self.res - self.ox
                if x0 <= x <= x1:
                    self.img[py][px] = value

    def wall(self, x0, y0, x1, y1):
        self.fill(x0, y0, x1, y1, self.WALL)

    def free(self, x0, y0, x1, y1):
        self.fill(x0, y0, x1, y1, self.FREE)

    def write(self, path, comment):
        data = b"P5\n# %s\n%d %d\n255\n" % (comment.encode(), self.w, self.h)
        data += bytes(v for row in self.img for v in row)
        if "--check" in sys.argv[1:]:
            with open(path, "rb") as committed:
                if committed.read() != data:
                    sys.exit("%s differs from what %s draws" % (path, sys.argv[0]))
            return
        with open(path, "wb") as out:
            out.write(data)
