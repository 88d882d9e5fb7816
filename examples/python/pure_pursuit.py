#!/usr/bin/env python3
"""A pure-pursuit planner written in Python drives the door scenario through
lookout.Env and prints the episode's summary.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/pure_pursuit.py [--seed 3]

Pure pursuit (Coulter, 1992): steer along the circle through the robot that
meets the global path a look-ahead distance ahead; the curvature is
2 sin(alpha) / L, alpha the bearing of that point. On top of it: turn in
place when the point is behind the robot, slow down near the goal, and stop
while a tracked person is close in front. The same class can be registered
as a profile (lookout.register_planner("pure-pursuit", PurePursuit)).
"""

import argparse
import json
import math
import os
import sys

import numpy as np

import lookout


class PurePursuit:
    def __init__(self, lookahead=0.8, speed=0.5, max_turn=1.0, stop_distance=1.0):
        self.lookahead = lookahead        # m, L
        self.speed = speed                # m/s, cruise
        self.max_turn = max_turn          # rad/s
        self.stop_distance = stop_distance  # m, clearance to a person ahead that stops the robot

    def plan(self, obs):
        x, y, yaw = obs["robot"][:3]
        target = self._target(obs, np.array([x, y]))
        dx, dy = target[0] - x, target[1] - y
        alpha = math.atan2(dy, dx) - yaw
        alpha = math.atan2(math.sin(alpha), math.cos(alpha))
        if abs(alpha) > math.pi / 3:  # behind or far to a side: turn in place
            return 0.0, math.copysign(self.max_turn, alpha)
        distance = math.hypot(dx, dy)
        to_goal = math.hypot(obs["goal"][0] - x, obs["goal"][1] - y)
        v = min(self.speed, 0.3 + 0.5 * to_goal) * math.cos(alpha)
        if self._person_ahead(obs, x, y, yaw):
            v = 0.0
        w = v * 2.0 * math.sin(alpha) / max(distance, 1e-6) if v > 0 else 2.0 * alpha
        return v, max(-self.max_turn, min(self.max_turn, w))

    def _target(self, obs, robot):
        """The first point of the global path at least L from the robot (the
        path's end, or the goal, when none is)."""
        path = obs["global_path"]
        if len(path) == 0:
            return obs["goal"][:2]
        far = np.nonzero(np.hypot(*(path - robot).T) >= self.lookahead)[0]
        return path[far[0]] if len(far) else path[-1]

    def _person_ahead(self, obs, x, y, yaw):
        heading = np.array([math.cos(yaw), math.sin(yaw)])
        for person in obs["people"]:
            offset = person[1:3] - (x, y)
            clearance = np.hypot(*offset) - person[5] - 0.34
            if clearance < self.stop_distance and offset @ heading > 0:
                return True
        return False


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    here = os.path.dirname(os.path.abspath(__file__))
    parser.add_argument("--scenario", default=os.path.join(here, "..", "..", "scenarios", "library", "door.yaml"))
    parser.add_argument("--seed", type=int, default=3)
    args = parser.parse_args()

    env = lookout.Env(args.scenario)
    planner = PurePursuit()
    obs, info = env.reset(seed=args.seed)
    total = 0.0
    while True:
        obs, reward, terminated, truncated, info = env.step(planner.plan(obs))
        total += reward
        if terminated or truncated:
            break
    summary = info["summary"]
    print(f"{summary['scenario']}: {summary['end_reason']} at {summary['sim_time_s']:.1f} s, "
          f"min distance to a person {summary['min_human_distance_m']:.2f} m, reward {total:.2f}")
    json.dump(summary, sys.stdout, indent=2)
    print()
    return 0 if summary["reached_goal"] else 1


if __name__ == "__main__":
    sys.exit(main())
