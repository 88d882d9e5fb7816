"""A planner written in Python as a profile of run and sweep; episodes in
Python threads, with the GIL released."""

import threading

import pytest

import lookout
from conftest import DOOR, without_wall_clock
from pure_pursuit import PurePursuit


def test_a_python_pure_pursuit_profile_reaches_the_goal_through_the_door():
    lookout.register_planner("test-pure-pursuit", PurePursuit, "the example's pure pursuit")
    assert "test-pure-pursuit" in lookout.planners()
    summary = lookout.run(DOOR, planner="test-pure-pursuit", seed=3)
    assert summary["planner"] == "test-pure-pursuit"
    assert summary["end_reason"] == "goal"
    assert (summary["collisions_static"], summary["collisions_human"]) == (0, 0)


def test_the_profile_drives_as_the_environment_does_with_the_same_planner():
    # The same commands from the same observations: the same episode.
    lookout.register_planner("test-pure-pursuit-2", PurePursuit)
    through_run = lookout.run(DOOR, planner="test-pure-pursuit-2", seed=4)
    env = lookout.Env(DOOR)
    planner = PurePursuit()
    obs, info = env.reset(seed=4)
    done = False
    while not done:
        obs, _, terminated, truncated, info = env.step(planner.plan(obs))
        done = terminated or truncated
    through_env = info["summary"]
    assert through_env["time_to_goal_s"] == through_run["time_to_goal_s"]
    assert through_env["path_length_m"] == through_run["path_length_m"]
    assert through_env["min_human_distance_m"] == through_run["min_human_distance_m"]


def test_a_callable_gets_the_observation_and_its_command_is_applied():
    seen = []

    def stand_still(obs):
        seen.append(obs)
        return (0.0, 0.0)

    lookout.register_planner("test-still", stand_still)
    summary = lookout.run(DOOR, planner="test-still", canonical=True, set={"simulation.time_limit": 1})
    assert summary["end_reason"] == "time_limit"
    assert summary["path_length_m"] == 0.0
    assert len(seen) == 11  # t = 0, 0.1, ..., 1.0
    assert seen[0]["robot"].tolist() == [1.5, 3.0, 0.0, 0.0, 0.0]
    assert seen[0]["scan"].size > 100


def test_an_object_is_reset_at_the_start_of_each_episode():
    class Counting:
        def __init__(self):
            self.resets = 0

        def reset(self):
            self.resets += 1

        def plan(self, obs):
            return (0.0, 0.0)

    planner = Counting()
    lookout.register_planner("test-counting", planner)
    for _ in range(2):
        lookout.run(DOOR, planner="test-counting", set={"simulation.time_limit": 0.5})
    assert planner.resets == 2


def test_registering_a_name_again_replaces_the_planner_and_builtins_are_refused():
    lookout.register_planner("test-replaced", lambda obs: (0.0, 0.0))
    lookout.register_planner("test-replaced", lambda obs: (0.4, 0.0))
    summary = lookout.run(DOOR, planner="test-replaced", canonical=True, set={"simulation.time_limit": 1})
    assert summary["path_length_m"] > 0.1
    with pytest.raises(ValueError, match="Lookout's own"):
        lookout.register_planner("cohan", lambda obs: (0.0, 0.0))
    with pytest.raises(TypeError):
        lookout.register_planner("test-not-callable", 42)


def broken(obs):
    raise ZeroDivisionError("the planner's own bug")


def test_an_exception_in_the_planner_reaches_the_caller():
    lookout.register_planner("test-broken", broken)
    with pytest.raises(ZeroDivisionError, match="the planner's own bug"):
        lookout.run(DOOR, planner="test-broken")
    lookout.register_planner("test-bad-command", lambda obs: 0.5)
    with pytest.raises(TypeError, match=r"expected the command \(v, w\)"):
        lookout.run(DOOR, planner="test-bad-command")
    lookout.register_planner("test-nan-command", lambda obs: (float("nan"), 0.0))
    with pytest.raises(ValueError, match=r"must be finite"):
        lookout.run(DOOR, planner="test-nan-command")


def test_a_sweep_runs_a_python_profile_on_two_threads_and_reports_its_failures(tmp_path):
    lookout.register_planner("test-sweep-pure-pursuit", PurePursuit)
    lookout.register_planner("test-broken", broken)
    rows = lookout.sweep(DOOR, planners="test-sweep-pure-pursuit,test-broken", seeds=[1, 2], jobs=2)
    by_profile = {(r["profile"], r["seed"]): r for r in rows}
    assert all(by_profile[("test-sweep-pure-pursuit", s)]["end_reason"] == "goal" for s in (1, 2))
    assert all(by_profile[("test-broken", s)]["failed"] for s in (1, 2))
    assert "the planner's own bug" in by_profile[("test-broken", 1)]["error"]


def test_episodes_in_threads_give_the_results_they_give_one_after_the_other():
    seeds = [1, 2, 3, 4]
    serial = [lookout.run(DOOR, planner="cohan", seed=s) for s in seeds]
    parallel = [None] * len(seeds)

    def run(i):
        parallel[i] = lookout.run(DOOR, planner="cohan", seed=seeds[i])

    threads = [threading.Thread(target=run, args=(i,)) for i in range(len(seeds))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert [without_wall_clock(s) for s in parallel] == [without_wall_clock(s) for s in serial]


def test_the_gil_is_released_while_an_episode_runs():
    # A Python thread counts while run() works: with the GIL held for the
    # whole episode it could not count at all until run() returned.
    count = 0
    stop = threading.Event()

    def counting():
        nonlocal count
        while not stop.is_set():
            count += 1

    counter = threading.Thread(target=counting)
    counter.start()
    try:
        before = count
        summary = lookout.run(DOOR, planner="cohan", seed=3)
        during = count - before
    finally:
        stop.set()
        counter.join()
    assert summary["reached_goal"]
    assert during > 1000
