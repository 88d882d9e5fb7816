"""examples/python/pure_pursuit.py drives the door scenario and prints its summary."""

import json
import os
import subprocess
import sys

from conftest import ROOT


def test_the_pure_pursuit_example_reaches_the_goal_and_prints_the_summary():
    result = subprocess.run([sys.executable, str(ROOT / "examples" / "python" / "pure_pursuit.py"), "--seed", "3"],
                            capture_output=True, text=True, env=dict(os.environ), timeout=120)
    assert result.returncode == 0, result.stderr
    first, rest = result.stdout.split("\n", 1)
    assert first.startswith("door: goal at ")
    summary = json.loads(rest)
    assert summary["reached_goal"] is True
    assert summary["planner"] == "python-env"
