"""lookout.Env: reset and step in the style of Gymnasium, driven by commands."""

import math

import numpy as np
import pytest

import lookout
from conftest import DOOR


def test_a_constant_command_moves_the_robot_by_the_ramped_distance():
    # door.yaml as written: the robot at (1.5, 3.0) facing +x, the nearest
    # wall 4.4 m ahead. (v, w) = (0.5, 0) from rest for 2 s: the base ramps at
    # 0.3 m/s^2, 0.003 m/s per 0.01 s physics step, v_k = 0.003 k up to
    # k = 166 (0.498), then 0.5. Distance = 0.01 * (0.003 * 166 * 167 / 2
    # + 34 * 0.5) = 0.01 * (41.583 + 17) = 0.58583 m.
    env = lookout.Env(DOOR, canonical=True)
    assert env.limits["max_linear_accel"] == 0.3
    obs, info = env.reset()
    assert info["time"] == 0.0
    np.testing.assert_allclose(obs["robot"], [1.5, 3.0, 0.0, 0.0, 0.0], atol=1e-9)
    for _ in range(20):
        obs, reward, terminated, truncated, info = env.step((0.5, 0.0))
        assert not terminated and not truncated
    assert info["time"] == pytest.approx(2.0)
    assert obs["robot"][0] == pytest.approx(1.5 + 0.58583, abs=1e-4)
    assert obs["robot"][1] == pytest.approx(3.0, abs=1e-6)
    assert obs["robot"][3] == pytest.approx(0.5, abs=1e-6)


def test_a_command_that_is_not_finite_is_refused():
    env = lookout.Env(DOOR, canonical=True)
    env.reset()
    for action in ((math.nan, 0.0), (0.2, math.inf)):
        with pytest.raises(ValueError, match="not finite"):
            env.step(action)
    obs, *_ = env.step((0.0, 0.0))  # the episode goes on after a refusal
    assert obs["time"] == pytest.approx(0.1)


def test_the_reward_is_the_progress_towards_the_goal():
    env = lookout.Env(DOOR, canonical=True)
    obs, _ = env.reset()
    before = obs["goal"][0] - obs["robot"][0]  # goal straight ahead on y = 3
    total = 0.0
    for _ in range(10):
        obs, reward, *_ = env.step((0.5, 0.0))
        total += reward
    assert total == pytest.approx(before - (obs["goal"][0] - obs["robot"][0]), abs=1e-9)
    assert total > 0.0


def test_reset_with_the_same_seed_gives_the_same_observation():
    env = lookout.Env(DOOR)
    first, _ = env.reset(seed=5)
    env.step((0.3, 0.1))
    again, _ = env.reset(seed=5)
    other, _ = env.reset(seed=6)
    assert first.keys() == again.keys()
    for key, value in first.items():
        assert np.array_equal(value, again[key]), key
    # The seed draws the start (variation: start_radius 0.15 m).
    assert not np.array_equal(first["robot"], other["robot"])


def test_the_observation_holds_the_scan_people_and_invisible_humans():
    env = lookout.Env(DOOR, canonical=True)
    obs, _ = env.reset()
    assert obs["scan"].ndim == 1 and obs["scan"].shape == obs["scan_angles"].shape
    assert obs["scan"].size > 100
    assert np.all(obs["scan"] <= obs["scan_range_max"])
    # The ray nearest straight ahead meets the dividing wall's face at
    # x = 5.9 (6 minus half its 0.2 m thickness): 4.4 m, beyond the doorway...
    # the doorway is straight ahead (y = 3), so it looks through it to the
    # far wall's face at x = 11.9: 10.4 m, or the lidar's range if shorter.
    ahead = np.argmin(np.abs(obs["scan_angles"]))
    assert obs["scan"][ahead] == pytest.approx(min(10.4, obs["scan_range_max"]), abs=0.05)
    assert obs["people"].shape[1] == 8 and obs["invisible_humans"].shape[1] == 4
    assert obs["global_path"].shape[1] == 2
    np.testing.assert_allclose(obs["global_path"][-1], [10.5, 3.0], atol=0.05)
    assert obs["passage"] in ("none", "door", "pillar", "wall")


def test_an_episode_ends_truncated_at_the_time_limit_with_the_summary():
    env = lookout.Env(DOOR, canonical=True, set={"simulation.time_limit": 1})
    env.reset()
    steps = 0
    while True:
        obs, reward, terminated, truncated, info = env.step((0.0, 0.0))
        steps += 1
        if terminated or truncated:
            break
    assert (steps, truncated, terminated) == (10, True, False)
    assert info["end_reason"] == "time_limit"
    assert info["summary"]["planner"] == "python-env"
    assert info["summary"]["steps"] == 11  # t = 0, 0.1, ..., 1.0
    with pytest.raises(RuntimeError, match="reset"):
        env.step((0.0, 0.0))
