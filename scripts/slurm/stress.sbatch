#!/bin/bash
# One shard of a stplan stress run per task of a Slurm job array.
#
#   sbatch --array=0-15 --cpus-per-task=8 scripts/slurm/stress.sbatch RUN_DIR [stplan stress options]
#
# Task i of an array 0..n-1 runs `stplan stress --shard i/n` into
# RUN_DIR/shard-i with --jobs set to the CPUs Slurm gave the task. Give the
# options of the whole run (--count, --seed, --obstacles, ...), the same for
# every task; --shard, --jobs and -o come from here. The stplan executable
# is $STPLAN when set, else stplan on PATH.
#
# Exit 3 of stplan stress (a plan collides, the checkers disagree) is a
# finding, not a failed job: the task exits 0 and the merge (merge.sbatch)
# gives the verdict. A requeued task (a node failure) runs its shard again
# into the same folder; the folder only counts for the merge once the run's
# completion marker is written, at its very end.
#SBATCH --job-name=stplan-stress
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail

fail() { echo "stress.sbatch: $*" >&2; exit 1; }

[ $# -ge 1 ] || fail "usage: sbatch --array=0-N [--cpus-per-task=C] stress.sbatch RUN_DIR [stplan stress options]"
run_dir=$1
shift
for arg in "$@"; do
  case "$arg" in
    --shard* | --jobs* | -j* | -o | -o?* | --output*) fail "$arg: set by this script (shard from the array, jobs from the allocation, -o RUN_DIR/shard-i)" ;;
  esac
done
[ -n "${SLURM_ARRAY_TASK_ID:-}" ] || fail "not a job array task: submit with sbatch --array=0-N"
# Shard i/n must be the task's index in 0..n-1; any other array (1-16, 0-30:2)
# would skip some scenarios and run no shard twice.
if [ "$SLURM_ARRAY_TASK_MIN" -ne 0 ] || [ "${SLURM_ARRAY_TASK_STEP:-1}" -ne 1 ] ||
  [ "$SLURM_ARRAY_TASK_MAX" -ne $((SLURM_ARRAY_TASK_COUNT - 1)) ]; then
  fail "the array must be 0-N with step 1 (got min $SLURM_ARRAY_TASK_MIN, max $SLURM_ARRAY_TASK_MAX, step ${SLURM_ARRAY_TASK_STEP:-1}, count $SLURM_ARRAY_TASK_COUNT)"
fi

shard="$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT"
jobs=${SLURM_CPUS_PER_TASK:-${SLURM_CPUS_ON_NODE:-1}}
out="$run_dir/shard-$SLURM_ARRAY_TASK_ID"
echo "stress.sbatch: job ${SLURM_ARRAY_JOB_ID}_$SLURM_ARRAY_TASK_ID on $(hostname -s): shard $shard, --jobs $jobs, -o $out (restart ${SLURM_RESTART_COUNT:-0})"
status=0
"${STPLAN:-stplan}" stress "$@" --shard "$shard" --jobs "$jobs" -o "$out" || status=$?
if [ "$status" -eq 3 ]; then
  echo "stress.sbatch: shard $shard has findings (exit 3); the merge reports them"
  exit 0
fi
exit "$status"
