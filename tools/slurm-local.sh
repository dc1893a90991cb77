#!/usr/bin/env bash
# A real single-node Slurm on this machine, for the tests and for trying the cluster
# path on a laptop: munged, slurmctld and slurmd on localhost (proctrack/linuxproc,
# task/none, no accounting), configured in a state folder of its own.
#
#   tools/slurm-local.sh start    # prints the SLURM_CONF line to export for sbatch/squeue
#   tools/slurm-local.sh status
#   tools/slurm-local.sh stop     # stops exactly the processes it started
#
# Needs root (slurmd and munged do) and Debian's slurm-wlm and munge
# (tools/install-deps.sh installs them). State: ${IRL_SLURM_DIR:-/tmp/irl-slurm};
# IRL_SLURM_MAX_ARRAY_SIZE sets the cluster's MaxArraySize (default 1001).

set -euo pipefail

dir=${IRL_SLURM_DIR:-/tmp/irl-slurm}
conf=$dir/slurm.conf
pids=$dir/pids

fail() { echo "slurm-local: $*" >&2; exit 2; }
alive() { [[ -f $pids ]] && while read -r name pid; do kill -0 "$pid" 2>/dev/null || return 1; done < "$pids"; }

start() {
  [[ $(id -u) -eq 0 ]] || fail "must run as root (slurmd and munged need it)"
  for cmd in munged slurmctld slurmd sinfo sbatch; do
    command -v "$cmd" > /dev/null || fail "'$cmd' not found: run tools/install-deps.sh (slurm-wlm, munge)"
  done
  if alive; then
    echo "slurm-local: already running ($(tr '\n' ' ' < "$pids"))"
    echo "export SLURM_CONF=$conf"
    return 0
  fi
  rm -f "$pids"
  mkdir -p "$dir"/spool/ctld "$dir"/spool/d "$dir"/log "$dir"/munge "$dir"/munge-key
  chmod 755 "$dir" "$dir"/munge
  chmod 700 "$dir"/munge-key
  chown munge:munge "$dir"/munge "$dir"/munge-key
  runuser -u munge -- test -x "$dir/munge" ||
    fail "user munge cannot reach $dir/munge: its parent folders must be world-executable"


  # munge: a key of our own, and a daemon with its own socket.
  local key=$dir/munge-key/munge.key socket=$dir/munge/munge.socket
  if [[ ! -s $key ]]; then
    dd if=/dev/urandom of="$key" bs=1024 count=1 status=none
    chown munge:munge "$key"
    chmod 400 "$key"
  fi
  runuser -u munge -- /usr/sbin/munged --key-file="$key" --socket="$socket" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" \
    --seed-file="$dir/munge/munged.seed"
  echo "munged $(cat "$dir/munge/munged.pid")" >> "$pids"

  local node cpus memory
  node=$(hostname -s)
  cpus=$(slurmd -C | sed -n 's/.*CPUs=\([0-9]*\).*/\1/p' | head -1)
  memory=$(slurmd -C | sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p' | head -1)
  cat > "$conf" <<CONF
ClusterName=irl-local
SlurmctldHost=localhost
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
ReturnToService=2
MaxArraySize=${IRL_SLURM_MAX_ARRAY_SIZE:-1001}

SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
StateSaveLocation=$dir/spool/ctld
SlurmdSpoolDir=$dir/spool/d
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
NodeName=$node NodeHostname=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=local Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
  # Slurm 24 (Debian 13) starts a cgroup plugin even under proctrack/linuxproc and
  # task/none, and slurmd fails where cgroups are a v1 hierarchy or absent (a chroot);
  # this cluster uses none. Slurm 22 (Debian 12) has no 'disabled' and needs no file.
  local major
  major=$(slurmd -V | sed -n 's/^slurm[^ ]* \([0-9]*\)\..*/\1/p')
  if [[ -n $major ]] && ((major >= 24)); then
    echo "CgroupPlugin=disabled" > "$dir/cgroup.conf"
  else
    rm -f "$dir/cgroup.conf"
  fi
  export SLURM_CONF=$conf
  slurmctld -c -f "$conf"
  for _ in $(seq 50); do [[ -s $dir/slurmctld.pid ]] && break; sleep 0.1; done
  echo "slurmctld $(cat "$dir/slurmctld.pid")" >> "$pids"
  slurmd -f "$conf"
  for _ in $(seq 50); do [[ -s $dir/slurmd.pid ]] && break; sleep 0.1; done
  echo "slurmd $(cat "$dir/slurmd.pid")" >> "$pids"

  for _ in $(seq 100); do
    if [[ $(sinfo -h -o %T 2>/dev/null) == idle* ]]; then
      echo "slurm-local: node $node idle ($cpus CPUs); state in $dir"
      echo "export SLURM_CONF=$conf"
      return 0
    fi
    sleep 0.2
  done
  sinfo >&2 || true
  tail -n 5 "$dir/log/slurmctld.log" "$dir/log/slurmd.log" >&2 || true
  fail "the node did not come up within 20 s (logs in $dir/log)"
}

stop() {
  [[ -f $pids ]] || { echo "slurm-local: not running"; return 0; }
  # Stop in reverse order of start, by the process ids recorded then.
  tac "$pids" | while read -r name pid; do
    if kill -0 "$pid" 2>/dev/null; then
      kill "$pid"
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -0 "$pid" 2>/dev/null && kill -9 "$pid"
    fi
    echo "slurm-local: stopped $name ($pid)"
  done
  rm -f "$pids"
}

case ${1:-} in
  start) start ;;
  stop) stop ;;
  status) if alive; then echo "running: $(tr '\n' ' ' < "$pids")"; else echo "not running"; exit 1; fi ;;
  -h | --help) sed -n '1{/^#!/d}; /^#/!q; s/^# \{0,1\}//p' "$0" ;;
  *) echo "usage: $0 start|stop|status (--help: what it does)" >&2; exit 2 ;;
esac
