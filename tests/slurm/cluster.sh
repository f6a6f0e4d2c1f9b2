#!/usr/bin/env bash
# A private one-machine Slurm cluster for tests: munged, slurmctld and slurmd with their
# own key, socket, configuration, ports, state, pid and log files, all under DIR.
# Nothing under /etc, /run or /var is read or written, so it runs beside a real cluster.
#
#   tests/slurm/cluster.sh start DIR   # then: export SLURM_CONF=DIR/slurm.conf
#   tests/slurm/cluster.sh stop DIR    # stops the daemons `start` started (by pid)
#   tests/slurm/cluster.sh logs DIR    # prints the daemons' logs
#   tests/slurm/cluster.sh finish DIR STATUS  # a test's EXIT trap: stop, and the logs
#                                             # when STATUS is a failure (not 0 or 77)
#
# start exits 0 when the node is idle (jobs can run), 77 when the daemons cannot run in
# this machine (missing packages, munged or a Slurm daemon refusing to start, the node
# never coming up), with the reason and the logs on stderr; ctest reports 77 as skipped.
# Every wait has a timeout. The daemons' output goes to DIR/log, never to the caller's
# stdout, and a watchdog stops them when the process that ran `start` exits, even by
# SIGKILL, so no daemon outlives its test.
set -euo pipefail

usage() {
  echo "usage: $0 start|stop|logs DIR, or $0 finish DIR STATUS" >&2
  exit 2
}
(($# == 2)) || [[ $# == 3 && $1 == finish ]] || usage
action=$1
dir=$2

# Waits up to $1 seconds for the command after it to succeed.
wait_for() {
  local seconds=$1
  shift
  local deadline=$((SECONDS + seconds))
  until "$@" >/dev/null 2>&1; do
    ((SECONDS < deadline)) || return 1
    sleep 0.5
  done
}

# Waits up to $2 seconds for the command after them to succeed while daemon $1 lives.
wait_up() {
  local name=$1 seconds=$2
  shift 2
  local deadline=$((SECONDS + seconds))
  until "$@" >/dev/null 2>&1; do
    alive "$dir/run/$name.started-pid" || return 1
    ((SECONDS < deadline)) || return 1
    sleep 0.5
  done
}

print_logs() {
  local f
  for f in "$dir"/log/*; do
    [[ -f $f ]] || continue
    echo "----- $f (last 40 lines)" >&2
    tail -n 40 "$f" >&2
  done
}

# Reason on stderr, logs, stop what started, exit 77 (skipped).
cannot_run() {
  echo "slurm cluster: cannot run here: $*" >&2
  print_logs
  stop_daemons
  exit 77
}

alive() { [[ -f $1 ]] && kill -0 "$(cat "$1")" 2>/dev/null; }

stop_daemons() {
  local name pidfile pid
  # slurmd first (it may have job steps), munged last (the others talk to it).
  for name in slurmd slurmctld munged; do
    pidfile=$dir/run/$name.started-pid
    [[ -f $pidfile ]] || continue
    pid=$(cat "$pidfile")
    if kill -0 "$pid" 2>/dev/null; then
      kill -TERM "$pid" 2>/dev/null || true
      if ! wait_for 15 bash -c "! kill -0 $pid"; then
        echo "slurm cluster: $name ($pid) ignored SIGTERM for 15 s; SIGKILL" >&2
        kill -KILL "$pid" 2>/dev/null || true
      fi
    fi
    rm -f "$pidfile"
  done
}

# Starts "$@" in the background as daemon $name, recording the pid we started.
start_daemon() {
  local name=$1
  shift
  "$@" </dev/null >>"$dir/log/$name.out" 2>&1 &
  echo $! >"$dir/run/$name.started-pid"
}

# Two free TCP ports on localhost, chosen now (so parallel runs do not clash).
free_ports() {
  python3 -c '
import socket
socks = [socket.socket() for _ in range(2)]
for s in socks:
    s.bind(("127.0.0.1", 0))
print(" ".join(str(s.getsockname()[1]) for s in socks))'
}

start() {
  local tool
  for tool in munged munge unmunge slurmctld slurmd sinfo sbatch python3; do
    command -v "$tool" >/dev/null || { echo "slurm cluster: cannot run here: $tool is not installed (scripts/install-deps.sh)" >&2; exit 77; }
  done
  ((EUID == 0)) || { echo "slurm cluster: cannot run here: slurmd must run as root (running as uid $EUID)" >&2; exit 77; }

  mkdir -p "$dir"/{etc,run,log,state,spool}
  # munged wants its socket reachable by everyone (execute on every directory above it;
  # the caller's too) and its key, log and seed directories writable by it alone.
  chmod 0711 "$dir" "$dir/run"
  chmod 0700 "$dir"/{etc,log,state,spool}
  local dir_abs
  dir_abs=$(cd "$dir" && pwd -P)
  dir=$dir_abs

  # munge: a private key (1024 random bytes, as mungekey makes) and socket.
  local key=$dir/etc/munge.key socket=$dir/run/munge.socket
  head -c 1024 /dev/urandom >"$key"
  chmod 0400 "$key"
  # A watchdog: when the caller (the test script) is gone, however it went (a SIGKILL
  # from ctest's timeout runs no trap), it stops the daemons.
  local owner=$PPID
  (
    while kill -0 "$owner" 2>/dev/null; do sleep 1; done
    stop_daemons
  ) </dev/null >>"$dir/log/watchdog.out" 2>&1 &

  start_daemon munged munged --foreground --socket="$socket" --key-file="$key" \
    --pid-file="$dir/run/munged.pid" --log-file="$dir/log/munged.log" \
    --seed-file="$dir/state/munged.seed"
  wait_up munged 20 bash -c "munge -n -S '$socket' | unmunge -S '$socket'" ||
    cannot_run "munged did not answer on its private socket within 20 s$(alive "$dir/run/munged.started-pid" || echo ' (it exited)')"

  # slurm.conf: this machine as controller and only node, its CPUs as slurmd -C sees them.
  local host node_line ctld_port slurmd_port
  host=$(hostname -s)
  node_line=$(slurmd -C 2>/dev/null | head -n 1) || true
  [[ $node_line == NodeName=* ]] || cannot_run "slurmd -C did not describe this node: $node_line"
  # The node as slurmd -C sees it, but without RealMemory (a node whose memory reads a few
  # MB lower later would be drained) and under the short hostname slurmd registers with.
  node_line=$(sed -e 's/ RealMemory=[0-9]*//' -e "s/^NodeName=[^ ]*/NodeName=$host/" <<<"$node_line")
  read -r ctld_port slurmd_port <<<"$(free_ports)"
  cat >"$dir/etc/slurm.conf" <<EOF
# Written by tests/slurm/cluster.sh: a private one-node cluster under $dir.
ClusterName=vkphongtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
SchedulerType=sched/backfill
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
MailProg=/bin/true
SlurmctldTimeout=30
SlurmdTimeout=60
InactiveLimit=0
MinJobAge=300
KillWait=5
Waittime=0
$node_line NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF=$dir/etc/slurm.conf
  # Nothing of an enclosing Slurm job may steer this cluster's commands.
  local v
  for v in $(compgen -e); do
    [[ $v == SLURM_* && $v != SLURM_CONF ]] && unset "$v"
  done

  start_daemon slurmctld slurmctld -D -c -f "$SLURM_CONF"
  wait_up slurmctld 30 scontrol ping ||
    cannot_run "slurmctld did not answer scontrol ping within 30 s$(alive "$dir/run/slurmctld.started-pid" || echo ' (it exited)')"
  start_daemon slurmd slurmd -D -f "$SLURM_CONF" -N "$host"
  wait_up slurmd 60 bash -c "[[ \$(sinfo -h -N -n '$host' -o %T) == idle ]]" ||
    cannot_run "node $host was not idle within 60 s$(alive "$dir/run/slurmd.started-pid" || echo ' (slurmd exited)'); sinfo: $(sinfo -N -h -o '%N %T %E' 2>&1 | head -n 3)"
  echo "slurm cluster: node $host idle (slurmctld port $ctld_port, slurmd port $slurmd_port); SLURM_CONF=$SLURM_CONF" >&2
}

case $action in
  start) start ;;
  stop) stop_daemons ;;
  logs) print_logs ;;
  finish)
    stop_daemons
    if (($3 != 0 && $3 != 77)); then print_logs; fi
    ;;
  *) usage ;;
esac
