#!/usr/bin/env python3
"""Runs the bad-input corpus (manifest.tsv, written by make_corpus.py).

    tests/corpus/run_corpus.py build/lookout [--jobs N] [--only REGEX]

From the repository root. For every case: `lookout ARGS` must exit with the
expected code within the timeout, its output (stdout and stderr) must match
the pattern, it must print no "internal error" and nothing of libpng's, and
it must leave nothing behind: {out} (a folder that does not exist before the
case) still does not exist, and no *.part file appears in tests/corpus/.
Exit 0 when every case passes, 1 otherwise, listing each failure.
"""

import argparse
import concurrent.futures
import os
import re
import shlex
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
TIMEOUT_S = 20  # a case that takes longer hangs


def read_manifest(path):
    cases = []
    for number, line in enumerate(path.read_text().splitlines(), 1):
        if not line or line.startswith("#"):
            continue
        name, code, pattern, args = line.split("\t")
        cases.append((number, name, int(code), pattern, args))
    return cases


def run_case(lookout, scratch, case):
    number, name, code, pattern, args = case
    out = Path(scratch) / name / "out"
    argv = [lookout] + shlex.split(args.replace("{out}", str(out)))
    started = time.monotonic()
    try:
        done = subprocess.run(argv, capture_output=True, text=True, errors="replace", timeout=TIMEOUT_S,
                              env=dict(os.environ, LC_ALL="C"))
    except subprocess.TimeoutExpired:
        return name, [f"manifest line {number}: no exit within {TIMEOUT_S} s (a hang)"], TIMEOUT_S
    seconds = time.monotonic() - started
    output = done.stdout + done.stderr
    problems = []
    if done.returncode != code:
        problems.append(f"exit {done.returncode}, expected {code}")
    if not re.search(pattern, output):
        problems.append(f"output does not match /{pattern}/")
    if "internal error" in output:
        problems.append("says 'internal error'")
    if "libpng" in output and not re.search(r"^error: .*\(libpng: ", output, re.M):
        problems.append("libpng printed its own message")
    if out.exists():
        problems.append(f"left {out} behind: {sorted(p.name for p in out.rglob('*'))}")
    if problems:
        problems = [f"manifest line {number}: " + "; ".join(problems), "  lookout " + args,
                    "  " + output.strip().replace("\n", "\n  ")[:600]]
    return name, problems, seconds


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("lookout")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--only", default="")
    args = parser.parse_args()
    lookout = str(Path(args.lookout).resolve())
    cases = [c for c in read_manifest(HERE / "manifest.tsv") if re.search(args.only, c[1])]
    parts_before = set(HERE.rglob("*.part"))
    failures = 0
    slowest = (0.0, "")
    with tempfile.TemporaryDirectory(prefix="lookout_corpus_") as scratch:
        with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
            for name, problems, seconds in pool.map(lambda c: run_case(lookout, scratch, c), cases):
                slowest = max(slowest, (seconds, name))
                if problems:
                    failures += 1
                    print(f"FAIL {name}\n" + "\n".join(problems))
    left = sorted(str(p) for p in set(HERE.rglob("*.part")) - parts_before)
    if left:
        failures += 1
        print("FAIL partial files left in tests/corpus: " + ", ".join(left))
    print(f"{len(cases) - failures} of {len(cases)} bad-input cases pass (slowest: {slowest[1]}, {slowest[0]:.2f} s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
