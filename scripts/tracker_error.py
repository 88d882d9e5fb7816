#!/usr/bin/env python3
"""How far the robot's tracker is from the truth, over runs of library scenes.

Runs `lookout inspect` for each scene and seed (profile cohan unless --planner
says otherwise) and compares, at every step where a person is seen, the
tracked position and velocity with the true ones. Prints the number of
compared steps and the RMS position and velocity errors (over both axes).

    scripts/tracker_error.py --scenes l_corner,doorway --seeds 1-5 \\
        [--lookout build/lookout] [--planner cohan] [--set KEY=VALUE ...]
"""

import argparse
import math
import os
import re
import subprocess
import sys

TRACKED = re.compile(r"  tracked #(\d+) at \(([-\d.]+), ([-\d.]+)\) moving \(([-\d.]+), ([-\d.]+)\), seen")
TRUE = re.compile(r"  human #(\d+) at \(([-\d.]+), ([-\d.]+)\) moving \(([-\d.]+), ([-\d.]+)\)")


def seeds_of(text):
    first, _, last = text.partition("-")
    return range(int(first), int(last or first) + 1)


def main():
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenes", required=True, help="library scene names, comma-separated")
    parser.add_argument("--seeds", required=True, help="FIRST-LAST or one seed")
    parser.add_argument("--lookout", default=os.path.join(here, "build", "lookout"))
    parser.add_argument("--planner", default="cohan")
    parser.add_argument("--set", action="append", default=[], help="a scenario key for every run, KEY=VALUE")
    args = parser.parse_args()

    position_sq = velocity_sq = 0.0
    steps = 0
    for scene in args.scenes.split(","):
        path = os.path.join(here, "scenarios", "library", scene + ".yaml")
        for seed in seeds_of(args.seeds):
            command = [args.lookout, "inspect", path, "--planner", args.planner, "--seed", str(seed)]
            for key_value in args.set:
                command += ["--set", key_value]
            run = subprocess.run(command, capture_output=True, text=True)
            if run.returncode != 0:
                sys.exit("lookout inspect failed for %s seed %d: %s" % (scene, seed, run.stderr.strip()))
            for step in run.stdout.split("\nt "):
                tracked = {int(m[0]): [float(v) for v in m[1:]] for m in TRACKED.findall(step)}
                truth = {int(m[0]): [float(v) for v in m[1:]] for m in TRUE.findall(step)}
                for person, t in tracked.items():
                    if person not in truth:
                        continue
                    h = truth[person]
                    position_sq += (t[0] - h[0]) ** 2 + (t[1] - h[1]) ** 2
                    velocity_sq += (t[2] - h[2]) ** 2 + (t[3] - h[3]) ** 2
                    steps += 1
    if steps == 0:
        sys.exit("no step saw anyone")
    print("steps %d, position error %.3f m RMS, velocity error %.3f m/s RMS"
          % (steps, math.sqrt(position_sq / steps), math.sqrt(velocity_sq / steps)))


if __name__ == "__main__":
    main()
