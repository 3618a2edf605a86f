#!/usr/bin/env bash
# A single-node Slurm on this machine, for tests: munged, slurmctld and
# slurmd from Debian's packages (slurm-wlm, munge), all on 127.0.0.1, the
# machine's cores as the node's CPUs, every file (config, munge key, state,
# spool, logs, pid files) under one folder. Daemons are started directly
# (no systemd: CI machines may have none) and stopped by their pid files.
#
#   bash scripts/slurm/local-cluster.sh up DIR     # prints the SLURM_CONF to export
#   bash scripts/slurm/local-cluster.sh down DIR   # stops what `up DIR` started
#
# Needs root: slurmd starts each job as the user who submitted it.
set -euo pipefail

die() { echo "local-cluster: $*" >&2; exit 1; }

# A TCP port nobody listens on, so a second cluster (another test) can run
# beside this one.
free_port() {
  local port
  for _ in $(seq 1 200); do
    port=$((20000 + RANDOM % 20000))
    (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null || { echo "$port"; return; }
  done
  die "no free TCP port found"
}

# Waits up to $1 seconds for the command in the other arguments to succeed.
wait_for() {
  local seconds=$1; shift
  local deadline=$((SECONDS + seconds))
  until "$@" >/dev/null 2>&1; do
    [ "$SECONDS" -lt "$deadline" ] || return 1
    sleep 0.5
  done
}

up() {
  local dir=$1
  [ "$(id -u)" -eq 0 ] || die "needs root (slurmd starts jobs as their user)"
  for tool in munged mungekey slurmctld slurmd sbatch squeue sinfo scontrol; do
    command -v "$tool" >/dev/null || die "$tool not found (Debian packages slurm-wlm and munge)"
  done
  mkdir -p "$dir"
  dir=$(cd "$dir" && pwd)
  mkdir -p "$dir"/{munge,state,spool/localhost,log,run}
  chmod 700 "$dir/munge"
  # munged refuses a key or socket folder that others may write to.
  mungekey --create --keyfile="$dir/munge/munge.key" --force
  chmod 600 "$dir/munge/munge.key"
  munged --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
    --pid-file="$dir/run/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$dir/munge/munge.seed"
  wait_for 10 test -S "$dir/munge/munge.socket" || die "munged did not start (see $dir/log/munged.log)"

  local host cpus
  host=$(hostname -s)
  cpus=$(nproc)
  cat > "$dir/slurm.conf" <<CONF
ClusterName=stplan-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool/%n
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
# No cgroups: containers and CI machines often have none to give.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SwitchType=switch/none
MpiDefault=none
# One line per finished job (array tasks included): the test reads how often each ran.
JobCompType=jobcomp/filetxt
JobCompLoc=$dir/log/jobcomp.txt
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SlurmdParameters=config_overrides
ReturnToService=2
SchedulerType=sched/backfill
MinJobAge=3600
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$dir/slurm.conf"
  slurmctld -f "$SLURM_CONF" || die "slurmctld did not start (see $dir/log/slurmctld.log)"
  slurmd -f "$SLURM_CONF" -N localhost || die "slurmd did not start (see $dir/log/slurmd.log)"
  wait_for 30 bash -c '[ "$(sinfo -h -n localhost -o %t)" = idle ]' ||
    die "the node did not come up idle: $(sinfo -h -N -o '%N %t %E' 2>&1) (see $dir/log/)"
  echo "$SLURM_CONF"
}

# Stops the daemons whose pid files are under DIR (TERM, then KILL after 10 s).
down() {
  local dir=$1 pid name
  for name in slurmd slurmctld munged; do
    pid=$(cat "$dir/run/$name.pid" 2>/dev/null) || continue
    kill -TERM "$pid" 2>/dev/null || continue
    for _ in $(seq 1 20); do kill -0 "$pid" 2>/dev/null || break; sleep 0.5; done
    kill -KILL "$pid" 2>/dev/null || true
  done
}

case "${1:-}" in
  up) [ $# -eq 2 ] || die "usage: $0 up DIR"; up "$2" ;;
  down) [ $# -eq 2 ] || die "usage: $0 down DIR"; down "$2" ;;
  *) die "usage: $0 up DIR | down DIR" ;;
esac
