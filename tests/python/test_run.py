"""lookout.run and lookout.sweep: the summary as `lookout run --json` prints
it, and bad input as lookout.InputError."""

import json
import os
import signal
import subprocess
import threading

import pytest

import lookout
from conftest import BINARY_DIR, DOOR, without_wall_clock


def test_run_returns_the_summary_the_command_line_prints(tmp_path):
    summary = lookout.run(DOOR, planner="cohan", seed=3)
    assert summary["reached_goal"] is True
    assert summary["end_reason"] == "goal"
    assert summary["planner"] == "cohan"
    assert summary["seed"] == 3
    printed = subprocess.run(
        [str(BINARY_DIR / "lookout"), "run", DOOR, "--planner", "cohan", "--seed", "3", "--json",
         "--out", str(tmp_path / "run")], check=True, capture_output=True, text=True).stdout
    # Every number bit for bit (both are summary.json's text read by json.loads).
    assert without_wall_clock(summary) == without_wall_clock(json.loads(printed))


def test_a_missing_scenario_file_is_an_input_error_naming_it(tmp_path):
    missing = str(tmp_path / "nowhere.yaml")
    with pytest.raises(lookout.InputError) as raised:
        lookout.run(missing)
    assert raised.value.file == missing
    assert missing in str(raised.value)
    assert isinstance(raised.value, ValueError)


def test_an_unknown_planner_is_an_input_error_listing_the_known_ones():
    with pytest.raises(lookout.InputError, match=r"unknown planner profile 'nope' \(known: simple, smb"):
        lookout.run(DOOR, planner="nope")


def test_a_bad_set_value_names_the_key():
    with pytest.raises(lookout.InputError) as raised:
        lookout.run(DOOR, set={"robot.radius": -1})
    assert "robot.radius" in str(raised.value)


def test_set_changes_the_scenario():
    # A time limit of 2 s ends the door crossing (about 20 s) at the limit.
    summary = lookout.run(DOOR, planner="simple", seed=1, set={"simulation.time_limit": 2})
    assert summary["end_reason"] == "time_limit"
    assert summary["sim_time_s"] == 2.0


def test_sweep_returns_one_row_per_run_with_the_runs_numbers(tmp_path):
    rows = lookout.sweep(DOOR, planners="simple", seeds=[1, 2], out=tmp_path / "sweep")
    assert [(r["scenario"], r["profile"], r["seed"]) for r in rows] == [("door", "simple", 1), ("door", "simple", 2)]
    assert all(r["complete"] and not r["failed"] for r in rows)
    assert (tmp_path / "sweep" / "runs.csv").exists()
    # The sweep's run is the episode lookout.run runs with the same seed.
    alone = lookout.run(DOOR, planner="simple", seed=2)
    assert rows[1]["time_to_goal_s"] == alone["time_to_goal_s"]
    assert rows[1]["min_human_distance_m"] == alone["min_human_distance_m"]
    assert rows[1]["reached_goal"] == 1.0


def test_sweep_without_out_leaves_nothing_behind():
    rows = lookout.sweep([DOOR], planners=["simple"], seeds="1", grid={"simulation.time_limit": [1, 2]})
    assert [r["point"] for r in rows] == [{"simulation.time_limit": "1"}, {"simulation.time_limit": "2"}]
    assert [r["sim_time_s"] for r in rows] == [1.0, 2.0]


def test_ctrl_c_stops_a_run_from_the_main_thread():
    # A standing robot never reaches the goal: only the interrupt ends the
    # run before its 3000 s, at the next simulated second.
    lookout.register_planner("test-standing", lambda obs: (0.0, 0.0))
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    try:
        timer.start()
        with pytest.raises(KeyboardInterrupt):
            lookout.run(DOOR, planner="test-standing", set={"simulation.time_limit": 3000})
    finally:
        timer.cancel()
        signal.signal(signal.SIGINT, previous)
