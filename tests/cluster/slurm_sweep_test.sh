#!/usr/bin/env bash
# End to end: a sweep run as a Slurm job array (scripts/slurm/sweep.sbatch) on
# a throwaway one-node cluster (scripts/slurm/cluster), then merged, gives the
# same tables as the same sweep run in one process: table.md, table.csv and
# table.json byte for byte, runs.csv but for its wall-clock columns.
#
#   tests/cluster/slurm_sweep_test.sh LOOKOUT SOURCE_DIR
#
# Exits 77 (CTest's skip) when not root or when Slurm or munge is not
# installed (scripts/setup-cluster installs them). Set KEEP_SLURM_TEST_DIR=1
# to keep the temporary folder (the cluster's logs, the outputs) on success
# too; it is kept anyway when the test fails.
# Every step has a timeout (together well under CTest's 900 s, so that the
# cluster is always stopped here rather than killed with the test).
set -euo pipefail

skip() {
  echo "SKIP: $*"
  exit 77
}
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

(($# == 2)) || fail "usage: $0 LOOKOUT SOURCE_DIR"
lookout=$1
source_dir=$2

[ "$(id -u)" -eq 0 ] || skip "needs root to run slurmd and munged"
for tool in slurmctld slurmd munged sbatch sinfo squeue; do
  command -v "$tool" > /dev/null || skip "$tool is not installed (scripts/setup-cluster installs slurm-wlm and munge)"
done
command -v python3 > /dev/null || skip "python3 is not installed (it compares runs.csv)"

cd "$source_dir"
[ -x "$lookout" ] || fail "no lookout binary at $lookout"
lookout=$(cd "$(dirname "$lookout")" && pwd -P)/$(basename "$lookout")

tmp=$(mktemp -d "${TMPDIR:-/tmp}/lookout-slurm-test.XXXXXX")
cluster_up=0
child=""
# run COMMAND...: runs it in the background and waits, so that a signal to
# this script is handled at once (and ends COMMAND) rather than after it.
run() {
  local status=0
  "$@" &
  child=$!
  wait "$child" || status=$?
  child=""
  return "$status"
}
finish() {
  local status=$?
  if [ -n "$child" ]; then
    kill -TERM "$child" 2> /dev/null || true
    wait "$child" 2> /dev/null || true
  fi
  if ((cluster_up)); then
    scripts/slurm/cluster stop "$tmp/cluster" || status=1
  fi
  if ((status == 0)) && [ -z "${KEEP_SLURM_TEST_DIR:-}" ]; then
    rm -rf "$tmp"
  else
    echo "the test's folder is kept: $tmp"
  fi
  exit "$status"
}
trap finish EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

elapsed() { echo "$((SECONDS - $1)) s"; }

# shellcheck disable=SC2054 # the comma is part of the planner list
sweep_args=(scenarios/library/door.yaml scenarios/library/corridor.yaml --planner simple,smb --seeds 1-3)
shards=3

t=$SECONDS
echo "== local sweep"
run timeout 240 "$lookout" sweep "${sweep_args[@]}" --jobs 2 --out "$tmp/local" --quiet ||
  fail "the local sweep failed (status $?)"
echo "local sweep done in $(elapsed "$t")"

t=$SECONDS
echo "== cluster start"
cluster_up=1
cluster_env=$(scripts/slurm/cluster start "$tmp/cluster") || fail "scripts/slurm/cluster start failed (its messages are above)"
eval "$cluster_env"
[ -n "${SLURM_CONF:-}" ] || fail "scripts/slurm/cluster start printed no SLURM_CONF"
echo "cluster up in $(elapsed "$t")"

t=$SECONDS
echo "== sharded sweep: a job array of $shards tasks"
mkdir -p "$tmp/logs"
status=0
LOOKOUT=$lookout run timeout 360 sbatch --wait --array=1-"$shards" \
  --output="$tmp/logs/lookout-sweep-%A_%a.log" \
  scripts/slurm/sweep.sbatch "$tmp/sharded" "${sweep_args[@]}" || status=$?
echo "array done in $(elapsed "$t") (sbatch --wait exited with $status)"
show_logs() {
  local log
  for log in "$tmp"/logs/*.log; do
    [ -f "$log" ] || continue
    echo "----- $log -----"
    cat "$log"
  done
}
if ((status != 0)); then
  show_logs
  timeout 15 squeue || true
  ((status != 124)) || fail "the job array did not finish within 360 s"
  fail "a task of the job array failed (sbatch --wait exited with $status)"
fi
logs=("$tmp"/logs/lookout-sweep-*.log)
((${#logs[@]} == shards)) || {
  show_logs
  fail "expected $shards task logs in $tmp/logs, found ${#logs[@]}"
}
for k in $(seq 1 "$shards"); do
  if [ ! -f "$tmp/sharded/shard-$k/runs.csv" ]; then
    show_logs
    fail "shard $k wrote no $tmp/sharded/shard-$k/runs.csv"
  fi
  grep -q "shard $k/$shards exited with 0" "$tmp"/logs/*.log || {
    show_logs
    fail "no log says shard $k/$shards exited with 0"
  }
done

t=$SECONDS
echo "== merge"
run timeout 60 "$lookout" sweep merge "$tmp"/sharded/shard-* --out "$tmp/merged" ||
  fail "sweep merge failed (status $?)"
echo "merged in $(elapsed "$t")"

echo "== compare the local sweep with the merged shards"
mismatch=0
for file in table.md table.csv table.json; do
  [ -f "$tmp/local/$file" ] || fail "the local sweep wrote no $file"
  [ -f "$tmp/merged/$file" ] || fail "the merge wrote no $file"
  if cmp -s "$tmp/local/$file" "$tmp/merged/$file"; then
    echo "$file: identical"
  else
    echo "$file: DIFFERS (local -> merged):"
    diff -u "$tmp/local/$file" "$tmp/merged/$file" | head -n 80 || true
    mismatch=1
  fi
done

# runs.csv without the wall-clock columns, found by their header names.
without_wall_clock() {
  python3 - "$1" << 'EOF'
import csv, sys
wall_clock = {"wall_time_s", "planner_ms_median", "planner_ms_p99"}
with open(sys.argv[1], newline="") as f:
    rows = list(csv.reader(f))
if not rows:
    sys.exit(f"{sys.argv[1]} is empty")
keep = [i for i, name in enumerate(rows[0]) if name not in wall_clock]
if len(keep) == len(rows[0]):
    sys.exit(f"{sys.argv[1]} has none of the columns {sorted(wall_clock)}")
out = csv.writer(sys.stdout, lineterminator="\n")
for row in rows:
    out.writerow([row[i] for i in keep if i < len(row)])
EOF
}
[ -f "$tmp/local/runs.csv" ] || fail "the local sweep wrote no runs.csv"
[ -f "$tmp/merged/runs.csv" ] || fail "the merge wrote no runs.csv"
without_wall_clock "$tmp/local/runs.csv" > "$tmp/local-runs.csv"
without_wall_clock "$tmp/merged/runs.csv" > "$tmp/merged-runs.csv"
rows=$(($(wc -l < "$tmp/local-runs.csv") - 1))
if cmp -s "$tmp/local-runs.csv" "$tmp/merged-runs.csv"; then
  echo "runs.csv: identical but for the wall-clock columns ($rows runs)"
else
  echo "runs.csv without the wall-clock columns: DIFFERS (local -> merged):"
  diff -u "$tmp/local-runs.csv" "$tmp/merged-runs.csv" | head -n 80 || true
  mismatch=1
fi
((rows > 0)) || fail "runs.csv holds no run"

((mismatch == 0)) || fail "the merged shards differ from the local sweep"
echo "PASS: $shards shards on Slurm, merged, match the local sweep"
