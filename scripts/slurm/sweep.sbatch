#!/usr/bin/env bash
# A `lookout sweep` spread over a Slurm job array: array task K of N runs
# shard K/N of the sweep, and a merge afterwards gives the sweep's tables.
#
# From the top of the clone (the build is build/lookout):
#
#   sbatch --array=1-N scripts/slurm/sweep.sbatch OUT_DIR SWEEP_ARGS...
#   # ... once every task has finished (squeue shows none left):
#   build/lookout sweep merge OUT_DIR/shard-* --out OUT_DIR/merged
#
# SWEEP_ARGS are those of `lookout sweep` without --out and --shard, e.g.
#
#   sbatch --array=1-3 scripts/slurm/sweep.sbatch runs/sweep \
#     scenarios/library/door.yaml scenarios/library/corridor.yaml \
#     --planner simple,smb --seeds 1-3
#
# Task K runs
#   $LOOKOUT sweep SWEEP_ARGS... --jobs C --shard K/N --out OUT_DIR/shard-K --quiet
# where N is the array's task count and C the task's CPUs (--cpus-per-task,
# 1 by default; pass --jobs or -j in SWEEP_ARGS to choose otherwise: lookout's
# own default, every core of the node, would crowd the node). The array must
# be numbered 1..N (--array=1-N, a throttle such as 1-N%4 is fine); merged
# shards give the same table.md, table.csv and table.json as the unsharded
# sweep, byte for byte, and the same runs.csv but for its wall-clock columns.
#
# A task run again (resubmitted, requeued) resumes its shard: the runs that
# are complete in OUT_DIR/shard-K are skipped.
#
# To wait in the shell instead: sbatch --wait --array=1-N ... (its exit status
# is the highest of the tasks'). To merge within Slurm, after the array's job
# id JOB:  sbatch --dependency=afterok:JOB --wrap \
#            "build/lookout sweep merge OUT_DIR/shard-* --out OUT_DIR/merged"
#
# LOOKOUT is the lookout binary, by default $SLURM_SUBMIT_DIR/build/lookout
# (the build in the folder sbatch was run from). A relative OUT_DIR is taken
# from that folder too, the job's working directory unless --chdir says other.
# Each task's output goes to lookout-sweep-JOB_K.log in the working directory
# (#SBATCH cannot put it under OUT_DIR, which is an argument); choose
# elsewhere with sbatch --output=DIR/lookout-sweep-%A_%a.log. Any #SBATCH
# default below can be overridden on sbatch's command line.
#
#SBATCH --job-name=lookout-sweep
#SBATCH --cpus-per-task=1
#SBATCH --ntasks=1
#SBATCH --output=lookout-sweep-%A_%a.log
set -euo pipefail

fail() {
  echo "sweep.sbatch: $*" >&2
  exit 2
}

(($# >= 2)) || fail "usage: sbatch --array=1-N scripts/slurm/sweep.sbatch OUT_DIR SWEEP_ARGS..."
[ -n "${SLURM_ARRAY_TASK_ID:-}" ] || fail "not an array task: submit with sbatch --array=1-N"
if [ "${SLURM_ARRAY_TASK_MIN:-1}" != 1 ] || [ "${SLURM_ARRAY_TASK_MAX:-}" != "${SLURM_ARRAY_TASK_COUNT:-}" ]; then
  fail "the array must be numbered 1..N (--array=1-N), not ${SLURM_ARRAY_TASK_MIN:-?}..${SLURM_ARRAY_TASK_MAX:-?} with ${SLURM_ARRAY_TASK_COUNT:-?} tasks"
fi

out_dir=$1
shift
jobs=(--jobs "${SLURM_CPUS_PER_TASK:-1}")
for arg in "$@"; do
  case $arg in
    --out | --out=* | --shard | --shard=*) fail "SWEEP_ARGS must not hold $arg: the script sets --out and --shard" ;;
    --jobs | --jobs=* | -j | -j*) jobs=() ;;
  esac
done

lookout=${LOOKOUT:-${SLURM_SUBMIT_DIR:-.}/build/lookout}
[ -x "$lookout" ] || fail "no lookout binary at $lookout (build it, or set LOOKOUT)"

shard="${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}"
mkdir -p "$out_dir"
command=("$lookout" sweep "$@" "${jobs[@]}" --shard "$shard" --out "$out_dir/shard-${SLURM_ARRAY_TASK_ID}" --quiet)
echo "lookout-sweep: job ${SLURM_ARRAY_JOB_ID:-?}_${SLURM_ARRAY_TASK_ID}, shard $shard, on $(hostname -s), in $(pwd)"
echo "lookout-sweep: ${command[*]}"
start=$SECONDS
status=0
"${command[@]}" || status=$?
echo "lookout-sweep: shard $shard exited with $status after $((SECONDS - start)) s"
exit "$status"
