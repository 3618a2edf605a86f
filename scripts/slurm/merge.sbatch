#!/bin/bash
# The merge of a stress job array (stress.sbatch): RUN_DIR/shard-* into
# RUN_DIR/all with stplan stress-merge, once every task has ended.
#
#   sbatch --dependency=afterany:ARRAY_JOB_ID scripts/slurm/merge.sbatch RUN_DIR [stress-merge options]
#
# afterany: the merge runs even when a task failed, and then fails itself,
# naming the missing shards (a folder without its completion marker does not
# count). The job's exit status is stress-merge's: 0 every plan passed, 3
# findings (a collision, a disagreement), 1 missing shards or bad input.
# The stplan executable is $STPLAN when set, else stplan on PATH.
#SBATCH --job-name=stplan-merge
set -euo pipefail

[ $# -ge 1 ] || { echo "merge.sbatch: usage: sbatch --dependency=afterany:JOB merge.sbatch RUN_DIR [options]" >&2; exit 1; }
run_dir=$1
shift
shopt -s nullglob
shards=("$run_dir"/shard-*)
[ ${#shards[@]} -gt 0 ] || { echo "merge.sbatch: no $run_dir/shard-* folder (did the array run?)" >&2; exit 1; }
echo "merge.sbatch: job $SLURM_JOB_ID: ${#shards[@]} shard folders into $run_dir/all"
exec "${STPLAN:-stplan}" stress-merge "${shards[@]}" -o "$run_dir/all" "$@"
