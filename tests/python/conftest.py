"""Shared by the Python package's tests: the paths, and a summary without the
numbers that differ from one run of the same episode to the next."""

import os
import pathlib
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
DOOR = str(ROOT / "scenarios" / "library" / "door.yaml")
BINARY_DIR = pathlib.Path(os.environ.get("LOOKOUT_BINARY_DIR", ROOT / "build"))
sys.path.insert(0, str(ROOT / "examples" / "python"))


def is_wall_clock(key):
    # As experiments/run_results.cpp's isWallClock, plus the files a run wrote.
    return (key.endswith("_ms") or key.endswith("_wall_s") or "_ms_" in key
            or key in ("wall_time_s", "files"))


def without_wall_clock(value):
    if isinstance(value, dict):
        return {k: without_wall_clock(v) for k, v in value.items() if not is_wall_clock(k)}
    if isinstance(value, list):
        return [without_wall_clock(v) for v in value]
    return value


@pytest.fixture
def door():
    return DOOR
