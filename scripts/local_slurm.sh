#!/usr/bin/env bash
# A private single-node Slurm on this machine, for trying scripts/slurm_sweep.sh and for its
# test: munged, slurmctld and slurmd run as the current user with their own key, socket,
# ports, state, spool and logs under DIR, beside (never touching) any Slurm or munge the
# machine already runs. Needs Debian's slurm-wlm and munge (scripts/setup.sh --slurm).
#
#   scripts/local_slurm.sh start DIR   start the daemons, wait until the node is idle, and
#                                      print the line that points sbatch/squeue at them
#   scripts/local_slurm.sh stop DIR    cancel the cluster's jobs, then stop exactly the
#                                      daemons `start` started (by the PIDs in DIR/pids)
#   scripts/local_slurm.sh check       exit 0 if slurmd can run here, else print why, exit 3
#
#   scripts/local_slurm.sh start /tmp/slurm && export SLURM_CONF=/tmp/slurm/slurm.conf
#   scripts/slurm_sweep.sh -n 2 configs/smoke.yaml; squeue; scripts/local_slurm.sh stop /tmp/slurm
set -euo pipefail

usage() {
  sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'
  exit "${1:-2}"
}
die() {
  echo "local_slurm.sh: $*" >&2
  exit 1
}

# A TCP port on 127.0.0.1 that nothing listens on (nothing answers a connection to it).
free_port() {
  local port
  for _ in $(seq 1 200); do
    port=$((20000 + RANDOM % 30000))
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then
      echo "$port"
      return
    fi
  done
  die "found no free TCP port in 20000-49999"
}

# Waits up to $2 seconds for the command "$3..." to succeed.
wait_for() {
  local what=$1 seconds=$2
  shift 2
  for _ in $(seq 1 $((seconds * 10))); do
    "$@" >/dev/null 2>&1 && return 0
    sleep 0.1
  done
  echo "local_slurm.sh: timed out after ${seconds} s waiting for $what" >&2
  return 1
}

# Starts "$2..." in the background with its output in DIR/log/$1.log and records its PID.
start_daemon() {
  local name=$1
  shift
  "$@" >"$dir/log/$name.out" 2>&1 &
  echo "$name $!" >>"$dir/pids"
}

# Why slurmd cannot start here, or nothing (status 1) when it can: Debian 12's slurmd reads
# /sys/fs/cgroup at start even with proctrack/linuxproc and task/none, and a chroot or a
# container without the cgroup mounts has none ("No filesystem mounted on /sys/fs/cgroup").
missing_cgroup() {
  if ! grep -qsE '^[^ ]+ /sys/fs/cgroup(/[^ ]*)? (cgroup2?|tmpfs) ' /proc/mounts; then
    echo "slurmd needs a cgroup filesystem on /sys/fs/cgroup and none is mounted here (a chroot or container without /sys/fs/cgroup); mount one or run where one is"
    return 0
  fi
  return 1
}

node_idle() {
  [ "$(sinfo --noheader --nodes="$node" --format=%t 2>/dev/null)" = idle ]
}

start() {
  for program in munged slurmctld slurmd sinfo; do
    command -v "$program" >/dev/null || die "$program is not installed (scripts/setup.sh --slurm installs slurm-wlm and munge)"
  done
  cgroup_problem=$(missing_cgroup) && die "$cgroup_problem"
  [ ! -e "$dir/pids" ] || die "$dir/pids exists: a cluster may still run there (scripts/local_slurm.sh stop $dir)"
  mkdir -p "$dir"/{munge,state,spool,log}
  chmod 700 "$dir/munge"
  local user node_cpus node_mb ctld_port slurmd_port
  user=$(id -un)
  node=$(hostname -s)
  node_cpus=$(nproc)
  # 90 % of the memory, in MB: a node that claims more than slurmd finds is drained.
  node_mb=$(awk '/^MemTotal:/ { printf "%d", $2 / 1024 * 0.9 }' /proc/meminfo)
  ctld_port=$(free_port)
  slurmd_port=$(free_port)
  while [ "$slurmd_port" = "$ctld_port" ]; do slurmd_port=$(free_port); done

  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$dir/munge/munge.key"
  cat >"$dir/slurm.conf" <<EOF
# A private single-node cluster written by scripts/local_slurm.sh.
ClusterName=otec-local
SlurmctldHost=$node(127.0.0.1)
SlurmUser=$user
SlurmdUser=$user
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
ReturnToService=2
# Finished jobs stay visible to squeue/scontrol for 10 minutes; cancelled ones get 5 s
# between SIGTERM and SIGKILL.
MinJobAge=600
KillWait=5
SlurmdTimeout=60
NodeName=$node NodeAddr=127.0.0.1 CPUs=$node_cpus RealMemory=$node_mb State=UNKNOWN
PartitionName=local Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF="$dir/slurm.conf"
  : >"$dir/pids"
  start_daemon munged munged --foreground --force --socket="$dir/munge/munge.socket" \
    --key-file="$dir/munge/munge.key" --pid-file="$dir/munge/munged.pid" --log-file="$dir/log/munged.log" \
    --seed-file="$dir/munge/munged.seed"
  wait_for "munged's socket" 20 test -S "$dir/munge/munge.socket" || { stop; exit 1; }
  start_daemon slurmctld slurmctld -D -i -f "$dir/slurm.conf"
  wait_for "slurmctld on port $ctld_port" 30 scontrol ping || { stop; exit 1; }
  start_daemon slurmd slurmd -D -N "$node" -f "$dir/slurm.conf"
  if ! wait_for "node $node to be idle" 60 node_idle; then
    tail -n 5 "$dir/log/slurmctld.log" "$dir/log/slurmd.log" >&2 || true
    stop
    exit 1
  fi
  echo "local Slurm running in $dir (node $node, $node_cpus CPUs, $node_mb MB, slurmctld port $ctld_port); use it with:"
  echo "  export SLURM_CONF=$dir/slurm.conf"
}

# The PID file's daemons that are still the programs we started (a PID can be reused).
our_pid_alive() {
  local pid=$1 name=$2
  kill -0 "$pid" 2>/dev/null && tr '\0' ' ' <"/proc/$pid/cmdline" 2>/dev/null | grep -q "$name"
}

stop() {
  [ -f "$dir/pids" ] || { echo "local_slurm.sh: no $dir/pids: nothing to stop" >&2; return 0; }
  export SLURM_CONF="$dir/slurm.conf"
  if grep -q '^slurmctld ' "$dir/pids" && scontrol ping >/dev/null 2>&1; then
    scancel --user="$(id -un)" >/dev/null 2>&1 || true
    wait_for "the cluster's jobs to end" 30 test -z "$(squeue --noheader --states=all --format=%T 2>/dev/null |
      grep -Ev '^(COMPLETED|CANCELLED|FAILED|TIMEOUT|NODE_FAIL|PREEMPTED|OUT_OF_MEMORY|BOOT_FAIL|DEADLINE)$')" || true
  fi
  # Daemons in the reverse order of their start: slurmd, slurmctld, munged.
  local name pid
  tac "$dir/pids" | while read -r name pid; do
    our_pid_alive "$pid" "$name" || continue
    kill -TERM "$pid" 2>/dev/null || true
    wait_for "$name (PID $pid) to stop" 15 bash -c "! kill -0 $pid 2>/dev/null" || kill -KILL "$pid" 2>/dev/null || true
  done
  rm -f "$dir/pids"
}

[ $# -ge 1 ] || usage
case "$1" in
  -h | --help) usage 0 ;;
  check)
    if reason=$(missing_cgroup); then
      echo "$reason"
      exit 3
    fi
    exit 0
    ;;
  start | stop) ;;
  *) usage ;;
esac
[ $# -eq 2 ] || usage
dir=$(realpath -m "$2")
node=$(hostname -s)
"$1"
