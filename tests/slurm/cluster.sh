# A single-node SLURM cluster for the tests, sourced by them: munged, slurmctld and slurmd on
# 127.0.0.1, with the key, slurm.conf, state and logs in one folder and free ports chosen here.
# Needs root (slurmd runs jobs as their user). `slurm_start` exits 77 (CTest's skip) where the
# daemons cannot start, unless OCCAM_REQUIRE_SLURM=1, where it fails; `slurm_stop` runs on exit.

slurm_unavailable() {
  if [ "${OCCAM_REQUIRE_SLURM:-0}" = 1 ]; then
    echo "SLURM required (OCCAM_REQUIRE_SLURM=1) but unavailable: $1" >&2
    exit 1
  fi
  echo "skipped: $1 (install slurm-wlm and munge, run as root; OCCAM_REQUIRE_SLURM=1 fails here)"
  exit 77
}

free_port() {
  /usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

# slurm_start FOLDER MAX_ARRAY_SIZE: the cluster up, its node idle, SLURM_CONF exported.
slurm_start() {
  local dir="$1" max_array_size="$2"
  [ "$(id -u)" -eq 0 ] || slurm_unavailable "not root"
  for tool in munged slurmctld slurmd sbatch squeue scontrol; do
    command -v "$tool" >/dev/null || slurm_unavailable "$tool not installed"
  done
  rm -rf "$dir"
  mkdir -p "$dir"/{munge,state,spool,log}
  SLURM_DIR="$(cd "$dir" && pwd)"
  trap slurm_stop EXIT
  head -c 1024 /dev/urandom >"$SLURM_DIR/munge/munge.key"
  chmod 700 "$SLURM_DIR/munge"
  chmod 400 "$SLURM_DIR/munge/munge.key"
  local socket="$SLURM_DIR/munge/munge.socket"
  munged -f --key-file="$SLURM_DIR/munge/munge.key" --socket="$socket" \
    --pid-file="$SLURM_DIR/munge/munged.pid" --log-file="$SLURM_DIR/munge/munged.log" \
    --seed-file="$SLURM_DIR/munge/munged.seed" || slurm_unavailable "munged did not start"
  cat >"$SLURM_DIR/slurm.conf" <<CONF
ClusterName=occamtest
SlurmctldHost=$(hostname -s)(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$SLURM_DIR/state
SlurmdSpoolDir=$SLURM_DIR/spool
SlurmctldPidFile=$SLURM_DIR/slurmctld.pid
SlurmdPidFile=$SLURM_DIR/slurmd.pid
SlurmctldLogFile=$SLURM_DIR/log/slurmctld.log
SlurmdLogFile=$SLURM_DIR/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SwitchType=switch/none
MpiDefault=none
MailProg=/bin/true
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
ReturnToService=2
MaxArraySize=$max_array_size
SlurmdParameters=config_overrides
NodeName=occamnode NodeAddr=127.0.0.1 NodeHostname=localhost CPUs=2 RealMemory=4000 State=UNKNOWN
PartitionName=debug Nodes=occamnode Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$SLURM_DIR/slurm.conf"
  timeout 30 slurmctld -i || slurm_unavailable "slurmctld did not start: $(tail -n 3 "$SLURM_DIR/log/slurmctld.log")"
  timeout 30 slurmd -N occamnode || slurm_unavailable "slurmd did not start: $(tail -n 3 "$SLURM_DIR/log/slurmd.log")"
  for _ in $(seq 1 60); do
    timeout 5 sinfo -h -o %T 2>/dev/null | grep -q idle && return 0
    sleep 1
  done
  slurm_unavailable "the node did not become idle in 60 s: $(tail -n 3 "$SLURM_DIR/log/slurmd.log")"
}

# Every job cancelled, every daemon stopped (asked first, then killed by its pid file).
slurm_stop() {
  [ -n "${SLURM_DIR:-}" ] || return 0
  timeout 10 scancel --quiet --full --user=root 2>/dev/null || true
  timeout 10 scontrol shutdown >/dev/null 2>&1 || true
  local pidfile pid
  for pidfile in "$SLURM_DIR/slurmd.pid" "$SLURM_DIR/slurmctld.pid" "$SLURM_DIR/munge/munged.pid"; do
    [ -f "$pidfile" ] || continue
    pid=$(cat "$pidfile")
    for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  SLURM_DIR=""
}

# slurm_wait SECONDS: until no job is pending or running, or fail.
slurm_wait() {
  for _ in $(seq 1 "$1"); do
    [ -z "$(timeout 10 squeue -h -o %i)" ] && return 0
    sleep 1
  done
  echo "jobs still queued after $1 s:"; squeue; exit 1
}
