#!/usr/bin/env bash
# A sweep's cost per episode beyond the episodes themselves (issue 15, item 3):
# wall time of `lookout sweep` on one job, divided by its runs, minus the mean
# of the runs' own wall_time_s (from their summary.json). What is left is the
# process start, loading, the tables and figures, and the per-run files.
#   bench/sweep_overhead.sh [LOOKOUT] [REPEATS]    (from the repository root)
set -euo pipefail
lookout=${1:-build/lookout}
repeats=${2:-3}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for ((r = 1; r <= repeats; r++)); do
  rm -rf "$out/s"
  start=$(date +%s.%N)
  "$lookout" sweep scenarios/library/door.yaml --planner simple --seeds 1-50 --jobs 1 --out "$out/s" > /dev/null 2>&1
  end=$(date +%s.%N)
  python3 - "$out/s" "$start" "$end" <<'PY'
import json, pathlib, sys
runs = [json.loads(p.read_text())["wall_time_s"] for p in pathlib.Path(sys.argv[1]).rglob("summary.json")]
wall = float(sys.argv[3]) - float(sys.argv[2])
print(f"{len(runs)} runs, wall {wall:.3f} s, {1000 * wall / len(runs):.1f} ms a run, "
      f"episodes {1000 * sum(runs) / len(runs):.1f} ms, overhead {1000 * (wall - sum(runs)) / len(runs):.2f} ms a run")
PY
done
