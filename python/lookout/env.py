"""lookout.Env: one scenario stepped from Python, in the style of Gymnasium
(without depending on it).

    env = lookout.Env("scenarios/library/door.yaml")
    obs, info = env.reset(seed=3)
    while True:
        obs, reward, terminated, truncated, info = env.step((v, w))
        if terminated or truncated:
            break
    print(info["summary"])

An action is the base command (v, w), m/s and rad/s, limited by the robot's
speeds and accelerations as any planner's command (env.limits). A step is one
control period (env.control_period, 0.1 s by default): the command is held
while the physics runs to the next control step, where the robot senses
again.

The observation is a dict of NumPy arrays, the same a registered Python
planner gets: time, robot [x, y, yaw, v, w], goal [x, y, yaw], scan (ranges)
and scan_angles (from the robot's heading), scan_range_max, people
(N x [id, x, y, vx, vy, radius, visible, time_since_seen]), invisible_humans
(M x [x, y, yaw, radius]), global_path (K x 2), passage (a name).

Reward, per step: the progress towards the goal (the decrease of the
straight-line distance, m), +10 on reaching the goal, -10 on ending by a
collision. terminated: at the goal, by the scenario's collision rule, or with
no path; truncated: at the time limit. info: time, step, passage,
collisions_human, collisions_static, end_reason (None until the end) and, at
the end, summary (the dict lookout.run returns).
"""

import math

from ._lookout import _EnvCore

GOAL_REWARD = 10.0
COLLISION_PENALTY = 10.0


class Env:
    def __init__(self, scenario, canonical=False, set=None):
        self._core = _EnvCore(str(scenario), canonical, set)
        self._distance = None
        spec = self._core.spec()
        self._next_seed = spec["seed"]
        self.name = spec["name"]
        self.control_period = spec["control_period"]
        self.time_limit = spec["time_limit"]
        self.robot_radius = spec["robot_radius"]
        self.goal_tolerance = spec["goal_tolerance"]
        self.limits = {k: spec[k] for k in
                       ("max_forward", "max_backward", "max_turn", "max_linear_accel", "max_angular_accel")}

    def reset(self, seed=None, options=None):
        """A new episode. seed: the episode's seed; None takes the scenario's
        own at the first reset and the previous seed + 1 after it."""
        del options  # Gymnasium's signature; Lookout takes none
        if seed is None:
            seed = self._next_seed
        obs, info = self._core.reset(seed)
        self._next_seed = seed + 1
        self._distance = _to_goal(obs)
        return obs, info

    def close(self):
        """Gymnasium's; an episode holds nothing to release."""

    def step(self, action):
        v, w = (float(x) for x in action)
        if not (math.isfinite(v) and math.isfinite(w)):
            raise ValueError(f"Env.step: the command ({v}, {w}) is not finite")
        obs, info = self._core.step(v, w)
        distance = _to_goal(obs)
        reward = self._distance - distance
        self._distance = distance
        end = info["end_reason"]
        if end == "goal":
            reward += GOAL_REWARD
        elif end == "collision":
            reward -= COLLISION_PENALTY
        terminated = end in ("goal", "collision", "no_path")
        truncated = end == "time_limit"
        return obs, reward, terminated, truncated, info


def _to_goal(obs):
    robot, goal = obs["robot"], obs["goal"]
    return math.hypot(goal[0] - robot[0], goal[1] - robot[1])
