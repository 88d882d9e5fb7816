"""Lookout from Python: run episodes and sweeps, drive the robot step by step,
plug in a planner written in Python.

    import lookout
    summary = lookout.run("scenarios/library/door.yaml", planner="cohan", seed=3)
    rows = lookout.sweep(["scenarios/library/door.yaml"], planners=["simple", "cohan"], seeds="1-3")
    env = lookout.Env("scenarios/library/door.yaml")
    obs, info = env.reset(seed=3)
    obs, reward, terminated, truncated, info = env.step((0.5, 0.0))
    lookout.register_planner("mine", lambda obs: (0.3, 0.0))

Episodes run with the GIL released: Python threads can run them in parallel.
"""

import tempfile

from ._lookout import InputError, __version__, planners, register_planner, run
from ._lookout import _sweep
from .env import Env

__all__ = ["Env", "InputError", "__version__", "planners", "register_planner", "run", "sweep"]


def _names(value):
    if value is None:
        return []
    if isinstance(value, str):
        return [name.strip() for name in value.split(",")]
    return list(value)


def sweep(scenarios, planners=None, seeds="1-10", grid=None, canonical=False, jobs=1, out=None, plots=False):
    """Runs scenarios x planner profiles x grid points x seeds, as `lookout sweep`,
    and returns one dict per run: its key (scenario, profile, point, seed, folder),
    whether it completed or failed (and the error), then every number of its
    summary.json (booleans as 0.0 and 1.0, null as None).

    scenarios: a file or a list of files; planners: names (None: each scenario's
    own); seeds: "1-10", [1, 2, 5] or an int; grid: {dotted key: [values]};
    jobs: episodes at once (threads, GIL released). out: the sweep's folder
    (its runs, runs.csv and tables stay there and a second call resumes it);
    None runs in a temporary folder, removed afterwards.
    """
    scenarios = [scenarios] if isinstance(scenarios, str) else list(scenarios)
    args = (scenarios, _names(planners), seeds, grid, canonical, jobs)
    if out is not None:
        return _sweep(*args, str(out), plots)
    with tempfile.TemporaryDirectory(prefix="lookout-sweep-") as folder:
        return _sweep(*args, folder, plots)
