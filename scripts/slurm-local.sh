#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for trying and testing `--backend slurm` without a
# real cluster: a munge key, a slurm.conf for localhost (CPUs and memory from this machine),
# munged, slurmctld and slurmd as background processes (no systemd), all state in one folder.
#
#   scripts/slurm-local.sh start [DIR]   # prints the `export SLURM_CONF=...` line to use
#   scripts/slurm-local.sh stop  [DIR]   # stops what start started, removes DIR
#   scripts/slurm-local.sh status [DIR]
#
# DIR defaults to $FULLBACK_SLURM_DIR or /tmp/fullback-slurm. Needs Debian 12's slurm-wlm and
# munge (`apt-get install slurm-wlm munge`); exits 3 when they are missing. Run as root or as
# an ordinary user: the daemons run as whoever starts them.
# Environment: FULLBACK_SLURM_PORT (slurmctld port; slurmd uses +1; default 16817).
set -euo pipefail

cmd="${1:-}"
dir="${2:-${FULLBACK_SLURM_DIR:-/tmp/fullback-slurm}}"
port="${FULLBACK_SLURM_PORT:-16817}"

need() {
  local missing=()
  for b in munged slurmctld slurmd sbatch squeue sinfo scontrol; do
    command -v "$b" >/dev/null 2>&1 || [ -x "/usr/sbin/$b" ] || missing+=("$b")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "slurm-local: Slurm is not installed (missing: ${missing[*]}); apt-get install slurm-wlm munge" >&2
    exit 3
  fi
}

bin() { command -v "$1" 2>/dev/null || echo "/usr/sbin/$1"; }

pid_alive() { [ -f "$1" ] && kill -0 "$(cat "$1")" 2>/dev/null; }

# Stops the process whose pid is in file $1: TERM, then KILL after 10 s.
stop_pid() {
  local f="$1" p
  [ -f "$f" ] || return 0
  p="$(cat "$f")"
  if kill -0 "$p" 2>/dev/null; then
    kill -TERM "$p" 2>/dev/null || true
    for _ in $(seq 100); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$p" 2>/dev/null && kill -KILL "$p" 2>/dev/null || true
  fi
  rm -f "$f"
}

write_conf() {
  local host cpus mem user
  host="$(hostname -s)"
  cpus="$(nproc)"
  # Leave some memory to the system; slurmd refuses a node that claims more than it has.
  mem="$(awk '/MemTotal/ {printf "%d", $2 / 1024 * 0.9}' /proc/meminfo)"
  user="$(id -un)"
  cat > "$dir/slurm.conf" <<EOF
# Written by scripts/slurm-local.sh: one node, this machine, no accounting, no cgroups.
ClusterName=fullback-local
SlurmctldHost=${host}(127.0.0.1)
SlurmctldPort=${port}
SlurmdPort=$((port + 1))
SlurmUser=${user}
SlurmdUser=${user}
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=${dir}/munge/munge.socket
StateSaveLocation=${dir}/ctld
SlurmdSpoolDir=${dir}/slurmd
SlurmctldPidFile=${dir}/slurmctld.pid
SlurmdPidFile=${dir}/slurmd.pid
SlurmctldLogFile=${dir}/slurmctld.log
SlurmdLogFile=${dir}/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
SlurmdTimeout=60
InactiveLimit=0
KillWait=10
MinJobAge=300
NodeName=${host} NodeAddr=127.0.0.1 CPUs=${cpus} RealMemory=${mem} State=UNKNOWN
PartitionName=local Nodes=${host} Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
EOF
}

start() {
  need
  if pid_alive "$dir/slurmctld.pid"; then
    echo "slurm-local: already running in $dir" >&2
    echo "export SLURM_CONF=$dir/slurm.conf"
    return 0
  fi
  mkdir -p "$dir/munge" "$dir/ctld" "$dir/slurmd"
  chmod 700 "$dir/munge"
  if [ ! -f "$dir/munge/munge.key" ]; then
    "$(bin mungekey)" --create --keyfile="$dir/munge/munge.key" 2>/dev/null ||
      dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  fi
  chmod 400 "$dir/munge/munge.key"
  write_conf
  export SLURM_CONF="$dir/slurm.conf"

  "$(bin munged)" --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
    --pid-file="$dir/munged.pid" --log-file="$dir/munged.log" --seed-file="$dir/munge/munge.seed"
  for _ in $(seq 50); do [ -S "$dir/munge/munge.socket" ] && break; sleep 0.1; done
  [ -S "$dir/munge/munge.socket" ] || { echo "slurm-local: munged did not start (see $dir/munged.log)" >&2; exit 1; }

  # -D keeps them in the foreground of their own background shell, so we know their pids.
  "$(bin slurmctld)" -D -i -f "$SLURM_CONF" > "$dir/slurmctld.out" 2>&1 &
  echo $! > "$dir/slurmctld.pid"
  "$(bin slurmd)" -D -f "$SLURM_CONF" > "$dir/slurmd.out" 2>&1 &
  echo $! > "$dir/slurmd.pid"

  # Ready when the node is idle (it starts as unknown/down until slurmd registers).
  for _ in $(seq 300); do
    state="$(sinfo -h -N -o '%t' 2>/dev/null | head -1 || true)"
    case "$state" in
      idle|mix|alloc) echo "export SLURM_CONF=$SLURM_CONF"; return 0;;
    esac
    if ! pid_alive "$dir/slurmctld.pid" || ! pid_alive "$dir/slurmd.pid"; then break; fi
    sleep 0.1
  done
  echo "slurm-local: the node did not come up (state '${state:-none}'); logs in $dir:" >&2
  tail -n 5 "$dir/slurmctld.log" "$dir/slurmd.log" "$dir/slurmctld.out" "$dir/slurmd.out" >&2 2>/dev/null || true
  stop
  exit 1
}

stop() {
  [ -d "$dir" ] || return 0
  # Jobs first, so slurmd does not leave their processes behind.
  if pid_alive "$dir/slurmctld.pid"; then
    SLURM_CONF="$dir/slurm.conf" scancel --quiet --user="$(id -un)" 2>/dev/null || true
    for _ in $(seq 50); do
      [ -z "$(SLURM_CONF="$dir/slurm.conf" squeue -h 2>/dev/null)" ] && break
      sleep 0.2
    done
  fi
  stop_pid "$dir/slurmd.pid"
  stop_pid "$dir/slurmctld.pid"
  stop_pid "$dir/munged.pid"
  rm -rf "$dir"
}

status() {
  for d in munged slurmctld slurmd; do
    if pid_alive "$dir/$d.pid"; then echo "$d: running (pid $(cat "$dir/$d.pid"))"; else echo "$d: stopped"; fi
  done
  [ -f "$dir/slurm.conf" ] && SLURM_CONF="$dir/slurm.conf" sinfo 2>/dev/null || true
}

case "$cmd" in
  start) start;;
  stop) stop;;
  status) status;;
  *) echo "usage: $0 start|stop|status [DIR]" >&2; exit 2;;
esac
