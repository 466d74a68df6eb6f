#!/usr/bin/env bash
# A single-node Slurm cluster on this machine, for the tests labelled `slurm` (README, "Beyond one
# machine"): munged, slurmctld and slurmd run as background processes (no systemd), with their
# configuration, state, logs and munge key under STATE_DIR. Run as root.
#
#   scripts/slurm-local.sh start  STATE_DIR   # writes STATE_DIR/slurm.conf, starts the daemons,
#                                             # waits until sinfo shows the node idle
#   scripts/slurm-local.sh status STATE_DIR   # the daemons' pids and sinfo
#   scripts/slurm-local.sh stop   STATE_DIR   # cancels the jobs, stops the daemons by their pids
#
# Clients use it with SLURM_CONF=STATE_DIR/slurm.conf (start prints the line to export).
# start fails with the daemons' logs when the node is not idle within SLURM_LOCAL_TIMEOUT seconds
# (default 60); stop leaves nothing of this instance running (instance_pids).
set -euo pipefail

usage() {
  echo "usage: $0 start|stop|status STATE_DIR" >&2
  exit 2
}
[ $# -eq 2 ] || usage
cmd="$1"
mkdir -p "$2"
state="$(cd "$2" && pwd)"
conf="$state/slurm.conf"
timeout="${SLURM_LOCAL_TIMEOUT:-60}"
daemons=(munged slurmctld slurmd)

pid_of() { cat "$state/$1.pid" 2>/dev/null || true; }
# A zombie is not alive: this sandbox's init may never reap the daemons once they exited.
alive() {
  [ -n "$1" ] && kill -0 "$1" 2>/dev/null || return 1
  local st
  st=$(sed 's/.*) //' "/proc/$1/stat" 2>/dev/null | cut -c1)
  [ -n "$st" ] && [ "$st" != Z ]
}

print_logs() {
  for f in "$state"/log/*.log; do
    [ -f "$f" ] || continue
    echo "----- $f (last 40 lines) -----" >&2
    tail -n 40 "$f" >&2
  done
}

fail() {
  echo "slurm-local: $*" >&2
  print_logs
  exit 1
}

# A TCP port that nothing listens on, and the one after it (slurmctld, slurmd), from 6817 up.
free_port_pair() {
  local used p
  used=$(ss -Htan 2>/dev/null | awk '{print $4}' | sed 's/.*://' | sort -u)
  for p in $(seq 6817 2 6999); do
    if ! grep -qx "$p" <<<"$used" && ! grep -qx "$((p + 1))" <<<"$used"; then
      echo "$p"
      return
    fi
  done
  fail "no free TCP port pair in 6817-7000"
}

write_conf() {
  local node port node_line
  node=$(hostname -s)
  port=$(free_port_pair)
  # The node's real CPUs, sockets, cores and memory, as slurmd itself detects them: a RealMemory
  # above the detected one would drain the node.
  node_line=$(slurmd -C | head -n 1)
  [[ "$node_line" == NodeName=* ]] || fail "slurmd -C printed no node line: $node_line"
  mkdir -p "$state/log" "$state/spool" "$state/ctld" "$state/munge"
  chmod 700 "$state/munge"
  # sched_interval and bf_interval of 1 s (defaults 60 and 30): a job that became eligible (its
  # dependency met, a CPU freed) starts within a second instead of the next periodic pass
  # (measured 2026-12-18, load average about 6 from other builds: a 4-task array and a
  # dependent merge of `true` took 2.4 s instead of 9 s).
  cat >"$conf" <<EOF
# Written by scripts/slurm-local.sh for a single-node cluster on $node (Slurm 22.05).
ClusterName=stiffxlocal
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$state/munge/munge.socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
SchedulerParameters=sched_min_interval=0,sched_interval=1,bf_interval=1
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
StateSaveLocation=$state/ctld
SlurmdSpoolDir=$state/spool
SlurmctldPidFile=$state/slurmctld.pidfile
SlurmdPidFile=$state/slurmd.pidfile
SlurmctldLogFile=$state/log/slurmctld.log
SlurmdLogFile=$state/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
KillWait=2
MinJobAge=600
$node_line NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=debug Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
}

start() {
  # A previous instance of this STATE_DIR that was never stopped (an interrupted test run).
  for d in "${daemons[@]}"; do
    if alive "$(pid_of "$d")"; then
      echo "slurm-local: $d of an earlier start still runs (pid $(pid_of "$d")): stopping it"
      stop
      break
    fi
  done
  for d in munged slurmctld slurmd; do
    command -v "$d" >/dev/null || fail "$d not found: install slurm-wlm and munge (scripts/setup.sh)"
  done
  local t0=$(($(date +%s%N) / 1000000))
  rm -rf "$state/log" "$state/spool" "$state/ctld" "$state/munge"
  write_conf
  # Every daemon carries STIFFX_SLURM_LOCAL, and so does what it starts (slurmstepd): that is
  # how stop finds what is left of this instance (instance_pids).
  export SLURM_CONF="$conf" STIFFX_SLURM_LOCAL="$state"
  dd if=/dev/urandom of="$state/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$state/munge/munge.key"
  # Foreground mode (-F, -D) with & gives the daemons' own pids; setsid detaches them from the
  # caller's terminal and process group, and no descriptor of the caller stays open in them.
  setsid munged -F -f --key-file="$state/munge/munge.key" --socket="$state/munge/munge.socket" \
    --pid-file="$state/munge/munged.pidfile" --seed-file="$state/munge/munged.seed" \
    --log-file="$state/log/munged.log" </dev/null >>"$state/log/munged.out.log" 2>&1 &
  echo $! >"$state/munged.pid"
  local t=0
  until [ -S "$state/munge/munge.socket" ]; do
    alive "$(pid_of munged)" || fail "munged exited"
    [ "$t" -lt $((timeout * 10)) ] || fail "munged made no socket in ${timeout} s"
    sleep 0.1
    t=$((t + 1))
  done
  setsid slurmctld -D -f "$conf" </dev/null >>"$state/log/slurmctld.out.log" 2>&1 &
  echo $! >"$state/slurmctld.pid"
  setsid slurmd -D -f "$conf" -N "$(hostname -s)" </dev/null >>"$state/log/slurmd.out.log" 2>&1 &
  echo $! >"$state/slurmd.pid"
  t=0
  local st=""
  while :; do
    for d in "${daemons[@]}"; do alive "$(pid_of "$d")" || fail "$d exited during start"; done
    st=$(sinfo -h -N -o %T 2>/dev/null || true)
    [ "$st" = idle ] && break
    [ "$t" -lt $((timeout * 5)) ] || fail "the node is not idle after ${timeout} s (sinfo: '${st}')"
    sleep 0.2
    t=$((t + 1))
  done
  echo "slurm-local: node $(hostname -s) idle $(($(date +%s%N) / 1000000 - t0)) ms after the" \
    "start; export SLURM_CONF=$conf"
}

# Processes of this instance: the daemons carry STIFFX_SLURM_LOCAL=STATE_DIR in their
# environment; slurmstepd (started by slurmd with an environment of its own) and slurmscriptd
# carry this SLURM_CONF and their name; a job's processes carry this SLURM_CONF and a
# SLURM_JOB_ID. A client shell that merely exported SLURM_CONF is none of them. grep runs
# without either variable, so that it does not find itself.
instance_pids() {
  local f p
  for f in $(env -u SLURM_CONF -u STIFFX_SLURM_LOCAL grep -lszxF -e "STIFFX_SLURM_LOCAL=$state" \
    -e "SLURM_CONF=$conf" /proc/[0-9]*/environ 2>/dev/null || true); do
    p=${f#/proc/}
    p=${p%/environ}
    [ "$p" = $$ ] || [ "$p" = "$PPID" ] || [ "$p" = "$BASHPID" ] && continue
    if grep -qszxF "STIFFX_SLURM_LOCAL=$state" "$f" || grep -qsz '^SLURM_JOB_ID=' "$f" ||
      grep -qsxE 'slurmstepd|slurmscriptd' "/proc/$p/comm"; then
      echo "$p"
    fi
  done
}

stop() {
  if alive "$(pid_of slurmctld)"; then
    SLURM_CONF="$conf" scancel --user=root --quiet 2>/dev/null || true
    local t=0
    while [ -n "$(SLURM_CONF="$conf" squeue -h -o %i 2>/dev/null || true)" ] && [ "$t" -lt 50 ]; do
      sleep 0.2
      t=$((t + 1))
    done
  fi
  # All three at once (each takes 1-2 s to shut down), then KILL what is left after 5 s.
  local d p t=0 pids=()
  for d in slurmd slurmctld munged; do
    p=$(pid_of "$d")
    alive "$p" && kill -TERM "$p" 2>/dev/null && pids+=("$p")
  done
  for p in "${pids[@]}"; do
    while alive "$p" && [ "$t" -lt 50 ]; do
      sleep 0.1
      t=$((t + 1))
    done
    alive "$p" && kill -KILL "$p" 2>/dev/null || true
  done
  # Anything left from this instance (a job step whose daemons are gone).
  for p in $(instance_pids); do kill -KILL "$p" 2>/dev/null || true; done
  sleep 0.2
  local left
  left=$(instance_pids)
  for d in "${daemons[@]}"; do
    p=$(pid_of "$d")
    alive "$p" && left="$left $p"
    rm -f "$state/$d.pid"
  done
  [ -z "${left// /}" ] || fail "still running after stop: $left"
  echo "slurm-local: stopped ($state)"
}

status() {
  local rc=0 d p
  for d in "${daemons[@]}"; do
    p=$(pid_of "$d")
    if alive "$p"; then echo "$d: running, pid $p"; else
      echo "$d: not running"
      rc=1
    fi
  done
  [ "$rc" -eq 0 ] && SLURM_CONF="$conf" sinfo -N
  return "$rc"
}

case "$cmd" in
  start) start ;;
  stop) stop ;;
  status) status ;;
  *) usage ;;
esac
