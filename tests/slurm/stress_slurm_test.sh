#!/usr/bin/env bash
# The Slurm scripts on a real single-node Slurm (scripts/slurm/local-cluster.sh):
# a 4-task stress array and its merge job, submitted with sbatch as
# docs/cluster.md shows. Checks that every shard ran exactly once, that the
# merged summary.json equals a single local run of the same options apart
# from "_seconds" values and that the merged results.jsonl has every seed
# once; then that a requeued task (Slurm reruns it into the same folder)
# still merges to the same result, that the merge job fails, naming it,
# when a shard is missing, that findings (exit 3) fail the merge job but not
# the tasks, and that an array not starting at 0 is refused. Every daemon it
# started is stopped on any exit.
#
#   bash tests/slurm/stress_slurm_test.sh STPLAN_BINARY
# Exit 0 pass, 1 fail, 77 skipped (no slurm-wlm/munge, or not root).
set -euo pipefail

repo=$(cd "$(dirname "$0")/../.." && pwd)
[ $# -eq 1 ] || { echo "usage: $0 STPLAN_BINARY" >&2; exit 1; }
export STPLAN
STPLAN=$(realpath "$1")

skip() { echo "SKIPPED: $*"; exit 77; }
for tool in munged mungekey slurmctld slurmd sbatch squeue scontrol jq; do
  command -v "$tool" >/dev/null ||
    skip "$tool is not installed (Debian packages slurm-wlm, munge and jq; bash scripts/install-deps.sh installs them)"
done
[ "$(id -u)" -eq 0 ] || skip "needs root to run slurmd"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/stplan-slurm.XXXXXX")
cluster="$tmp/cluster"
passed=0
cleanup() {
  bash "$repo/scripts/slurm/local-cluster.sh" down "$cluster" || true
  if [ "$passed" -ne 1 ]; then
    echo "--- logs of the failed run ($tmp) ---"
    tail -n 30 "$tmp"/runs/logs/* "$cluster"/log/*.log 2>/dev/null || true
  fi
  rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 143' TERM
trap 'exit 130' INT
fail() { echo "FAIL: $*"; exit 1; }
start=$SECONDS

export SLURM_CONF
SLURM_CONF=$(timeout 60 bash "$repo/scripts/slurm/local-cluster.sh" up "$cluster")
echo "slurm up in $((SECONDS - start)) s ($(nproc) CPUs)"

# The whole run: 200 fields, bounded by nodes rather than wall-clock so that
# every run of it gives the same results (the options of the array below).
opts=(--count 200 --seed 7100 --obstacles 3..12 --speed-ratio 2 --pieces 2 --shapes box,polygon
  --node-limit 20000 --time-limit 120 --no-png)
mkdir -p "$tmp/runs/logs"
timeout 400 "$STPLAN" stress "${opts[@]}" -o "$tmp/local" >"$tmp/runs/logs/local.out" 2>&1 &
local_pid=$!

# Waits (at most $1 s) until none of the jobs $2 is pending, running or requeued.
wait_jobs() {
  local deadline=$((SECONDS + $1))
  while [ -n "$(squeue -h -j "$2" -t PD,CF,R,CG,RQ,RH,RF,S -o %i 2>/dev/null)" ]; do
    [ "$SECONDS" -lt "$deadline" ] || { squeue -j "$2"; fail "jobs $2 still running after $1 s"; }
    sleep 1
  done
}
# The state and exit code of one job (or array task "ID_i").
job_state() {
  local record
  record=$(scontrol show job -o "$1")
  echo "$(grep -o '\bJobState=[A-Z_]*' <<<"$record" | cut -d= -f2) $(grep -o '\bExitCode=[0-9:]*' <<<"$record" | cut -d= -f2)"
}
# A JSON file without the values under keys ending in "_seconds".
strip_seconds() { jq -S 'walk(if type == "object" then with_entries(select(.key | endswith("_seconds") | not)) else . end)' "$1"; }

# The commands of docs/cluster.md, word for word, from a folder that holds
# the repository's scripts/.
cd "$tmp"
ln -s "$repo/scripts" scripts
array=$(sbatch --parsable --array=0-3 --cpus-per-task=1 --output=runs/logs/stress-%a.out \
  scripts/slurm/stress.sbatch runs/1 --count 200 --seed 7100 --obstacles 3..12 --speed-ratio 2 \
  --pieces 2 --shapes box,polygon --node-limit 20000 --time-limit 120 --no-png)
merge=$(sbatch --parsable --dependency=afterany:"$array" --output=runs/logs/merge.out \
  scripts/slurm/merge.sbatch runs/1)
echo "submitted array $array and merge $merge"
wait_jobs 420 "$array,$merge"
wait "$local_pid" || fail "local run: exit $? ($(tail -n 3 "$tmp/runs/logs/local.out"))"
echo "array and merge done in $((SECONDS - start)) s"

# Every shard ran exactly once, with the CPUs it was given, and completed.
for i in 0 1 2 3; do
  runs=$(grep -c "ArrayJobId=$array ArrayTaskId=$i " "$cluster/log/jobcomp.txt" || true)
  [ "$runs" -eq 1 ] || fail "shard $i ran $runs times"
  [ "$(job_state "${array}_$i")" = "COMPLETED 0:0" ] || fail "task $i: $(job_state "${array}_$i")"
  grep -q "shard $i/4, --jobs 1," "$tmp/runs/logs/stress-$i.out" || fail "task $i: $(head -n 1 "$tmp/runs/logs/stress-$i.out")"
  [ -f "$tmp/runs/1/shard-$i/complete.json" ] || fail "shard $i has no completion marker"
done
[ "$(job_state "$merge")" = "COMPLETED 0:0" ] || fail "merge job: $(job_state "$merge")"

# The merge equals the single run.
check_merged() {
  diff <(strip_seconds "$tmp/local/summary.json") <(strip_seconds "$tmp/runs/1/all/summary.json") ||
    fail "$1: merged summary.json differs from the local run's"
  diff <(jq -c 'del(.plan_seconds, .check_seconds, .replay_seconds)' "$tmp/local/results.jsonl") \
    <(jq -c 'del(.plan_seconds, .check_seconds, .replay_seconds)' "$tmp/runs/1/all/results.jsonl") ||
    fail "$1: merged results.jsonl differs from the local run's"
  [ "$(jq -r .seed "$tmp/runs/1/all/results.jsonl" | sort -n | uniq | wc -l)" -eq 200 ] &&
    [ "$(wc -l <"$tmp/runs/1/all/results.jsonl")" -eq 200 ] &&
    diff -q <(jq -r .seed "$tmp/runs/1/all/results.jsonl" | sort -n) <(seq 7100 7299) >/dev/null ||
    fail "$1: merged results.jsonl does not hold seeds 7100..7299 once each"
  for f in summary.png report.html complete.json; do [ -f "$tmp/runs/1/all/$f" ] || fail "$1: no $f in the merge"; done
}
check_merged "first merge"
echo "shards ran once each; merge equals the local run ($((SECONDS - start)) s)"

# Slurm reruns a task after a node failure: task 2 again, into its folder.
scontrol requeue "${array}_2"
# Slurm holds a requeued job for two minutes; no node needs to recover here.
scontrol update JobId="${array}_2" StartTime=now
wait_jobs 120 "${array}_2"
[ "$(grep -c "ArrayJobId=$array ArrayTaskId=2 " "$cluster/log/jobcomp.txt")" -ge 2 ] || fail "task 2 was not requeued"
grep -q "restart 1" "$tmp/runs/logs/stress-2.out" || fail "task 2: no second run in its log"
rm -rf "$tmp/runs/1/all"
merge2=$(sbatch --parsable --output=runs/logs/merge2.out scripts/slurm/merge.sbatch runs/1)
wait_jobs 120 "$merge2"
[ "$(job_state "$merge2")" = "COMPLETED 0:0" ] || fail "merge after the requeue: $(job_state "$merge2")"
check_merged "merge after the requeue"
echo "a requeued shard merges to the same result ($((SECONDS - start)) s)"

# A missing shard fails the merge job and is named.
rm -rf "$tmp/runs/1/shard-1" "$tmp/runs/1/all"
merge3=$(sbatch --parsable --output=runs/logs/merge3.out scripts/slurm/merge.sbatch runs/1)
wait_jobs 120 "$merge3"
[ "$(job_state "$merge3")" = "FAILED 1:0" ] || fail "merge without shard 1: $(job_state "$merge3")"
grep -q "missing shard 1/4" "$tmp/runs/logs/merge3.out" || fail "merge without shard 1: $(cat "$tmp/runs/logs/merge3.out")"
[ ! -e "$tmp/runs/1/all/summary.json" ] || fail "merge without shard 1 wrote a summary"
echo "a missing shard fails the merge job ($((SECONDS - start)) s)"

# Findings (grazing plans without a safety margin: the checkers disagree)
# do not fail the tasks; the merge job fails with them (exit 3). An array
# that does not start at 0 is refused by every task, naming the problem.
grazing=(--count 8 --seed 500 --obstacles 6 --safety-margin 0 --no-png)
found=$(sbatch --parsable --array=0-1 --output=runs/logs/grazing-%a.out scripts/slurm/stress.sbatch runs/2 "${grazing[@]}")
verdict=$(sbatch --parsable --dependency=afterany:"$found" --output=runs/logs/grazing-merge.out \
  scripts/slurm/merge.sbatch runs/2)
shifted=$(sbatch --parsable --array=1-2 --output=runs/logs/shifted-%a.out scripts/slurm/stress.sbatch runs/3 "${grazing[@]}")
wait_jobs 120 "$found,$verdict,$shifted"
for i in 0 1; do
  [ "$(job_state "${found}_$i")" = "COMPLETED 0:0" ] || fail "grazing task $i: $(job_state "${found}_$i")"
done
grep -q "has findings (exit 3)" runs/logs/grazing-*.out || fail "no grazing task reported its findings"
[ "$(job_state "$verdict")" = "FAILED 3:0" ] || fail "merge of the grazing run: $(job_state "$verdict")"
for i in 1 2; do
  [ "$(job_state "${shifted}_$i")" = "FAILED 1:0" ] || fail "array 1-2, task $i: $(job_state "${shifted}_$i")"
  grep -q "the array must be 0-N with step 1" "runs/logs/shifted-$i.out" || fail "array 1-2, task $i: $(cat "runs/logs/shifted-$i.out")"
done
[ ! -e runs/3 ] || fail "array 1-2 wrote runs/3"
echo "findings fail the merge, not the tasks; an array not from 0 is refused ($((SECONDS - start)) s)"

passed=1
echo "PASSED in $((SECONDS - start)) s"
