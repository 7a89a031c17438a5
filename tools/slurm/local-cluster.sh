#!/usr/bin/env bash
# A one-node SLURM cluster on this machine, for testing the workflow's SLURM profile for real.
#   bash tools/slurm/local-cluster.sh start   # install slurm-wlm and munge if missing, configure, start, wait
#   bash tools/slurm/local-cluster.sh stop    # cancel all jobs, stop the daemons
#   bash tools/slurm/local-cluster.sh install # only install the packages (.ci/install does this)
# Run as root (as CI does). The node gets this machine's CPUs and memory (from `slurmd -C`), one
# partition `local`, no accounting (the executor plugin then asks squeue, so MinJobAge is long).
# An /etc/slurm/slurm.conf not written by this script (a real cluster's) is never overwritten.
set -euo pipefail
CONF=/etc/slurm/slurm.conf
MARK="# written by tools/slurm/local-cluster.sh"
SPOOL=/var/spool/slurm-local

install() {
  # libpmix-dev: Slurm's PMIx plugin (srun --mpi=pmix, which Open MPI needs) opens the unversioned libpmix.so
  if ! command -v slurmctld >/dev/null 2>&1 || ! command -v munged >/dev/null 2>&1 ||
    [ ! -e /usr/lib/x86_64-linux-gnu/pmix2/lib/libpmix.so ]; then
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends slurm-wlm munge libpmix-dev >/dev/null
  fi
}

configure() {
  if [ -e "$CONF" ] && ! grep -qF "$MARK" "$CONF"; then
    echo "local-cluster: $CONF exists and was not written by this script; not touching it" >&2
    exit 1
  fi
  local node hardware memory
  node=$(hostname -s)
  hardware=$(slurmd -C | head -1 | sed 's/^NodeName=[^ ]* //; s/ RealMemory=.*//')  # CPUs, sockets, cores, threads
  memory=$(slurmd -C | sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p')
  mkdir -p /etc/slurm "$SPOOL/ctld" "$SPOOL/d"
  cat >"$CONF" <<EOF
$MARK
ClusterName=local
SlurmctldHost=$node
SlurmUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=pmix
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
StateSaveLocation=$SPOOL/ctld
SlurmdSpoolDir=$SPOOL/d
SlurmctldPidFile=/run/slurmctld.pid
SlurmdPidFile=/run/slurmd.pid
SlurmctldLogFile=/var/log/slurmctld.log
SlurmdLogFile=/var/log/slurmd.log
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
ReturnToService=2
MinJobAge=600
KillWait=10
InactiveLimit=0
NodeName=$node $hardware RealMemory=$((memory - 1024)) State=UNKNOWN
PartitionName=local Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
}

start_munge() {
  if ! pgrep -x munged >/dev/null; then
    [ -s /etc/munge/munge.key ] || mungekey --create --force
    mkdir -p /run/munge /var/log/munge /var/lib/munge
    chown munge:munge /etc/munge/munge.key /run/munge /var/log/munge /var/lib/munge
    chmod 0400 /etc/munge/munge.key
    runuser -u munge -- /usr/sbin/munged
  fi
  munge -n | unmunge >/dev/null
}

start() {
  install
  configure
  start_munge
  pgrep -x slurmctld >/dev/null || slurmctld -c  # -c: a clean start, no jobs of a cluster stopped earlier
  pgrep -x slurmd >/dev/null || slurmd
  for _ in $(seq 120); do
    if [ "$(sinfo -h -o %T 2>/dev/null)" = idle ]; then
      echo "local-cluster: node $(hostname -s) idle ($(sinfo -h -o '%c CPUs, %m MB'))"
      return 0
    fi
    scontrol update nodename="$(hostname -s)" state=resume >/dev/null 2>&1 || true
    sleep 0.5
  done
  echo "local-cluster: the node did not become idle; see /var/log/slurmctld.log and /var/log/slurmd.log" >&2
  sinfo >&2 || true
  exit 1
}

stop() {
  scancel --user root >/dev/null 2>&1 || true
  for daemon in slurmd slurmctld slurmstepd munged; do
    pkill -x "$daemon" 2>/dev/null || true
  done
  for daemon in slurmd slurmctld slurmstepd munged; do
    for _ in $(seq 50); do pgrep -x "$daemon" >/dev/null || break; sleep 0.2; done
    pkill -9 -x "$daemon" 2>/dev/null || true  # one that hangs (a step stuck in launch)
  done
  echo "local-cluster: stopped"
}

case "${1:-}" in
  install) install ;;
  start) start ;;
  stop) stop ;;
  *) echo "usage: $0 install|start|stop" >&2; exit 2 ;;
esac
