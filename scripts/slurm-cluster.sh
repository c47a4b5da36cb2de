#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# A real single-node Slurm cluster on this machine, for the campaign tests (docs/campaigns.md):
# munged with its own key, slurmctld and slurmd with a configuration written into STATE_DIR,
# every daemon's files kept there. `start STATE_DIR` prints the SLURM_CONF to export;
# `stop STATE_DIR` ends the daemons it started. Needs root (slurmd runs jobs as their user) and
# the Debian packages slurm-wlm and munge.
set -euo pipefail
action=${1:?usage: slurm-cluster.sh start|stop STATE_DIR}
state=$(realpath -m "${2:?usage: slurm-cluster.sh start|stop STATE_DIR}")

stop_daemons() {
  for pidfile in "$state"/slurmd.pid "$state"/slurmctld.pid "$state"/munged.pid; do
    [ -f "$pidfile" ] || continue
    pid=$(cat "$pidfile")
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$pidfile"
  done
}

if [ "$action" = stop ]; then
  stop_daemons
  exit 0
fi
[ "$action" = start ] || { echo "slurm-cluster.sh: unknown action '$action'" >&2; exit 2; }
[ "$(id -u)" -eq 0 ] || { echo "slurm-cluster.sh: needs root (slurmd)" >&2; exit 2; }
for program in munged slurmctld slurmd sbatch; do
  command -v "$program" >/dev/null || { echo "slurm-cluster.sh: $program is missing (apt-get install slurm-wlm munge)" >&2; exit 2; }
done
mkdir -p "$state"/munge "$state"/spool/ctld "$state"/spool/d "$state"/log
chmod 700 "$state"/munge
host=$(hostname -s)
cpus=$(nproc)
memory=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 - 1024 ))

# munge: a key of its own, its socket in the state folder (the clients find it through
# slurm.conf's AuthInfo).
dd if=/dev/urandom bs=1 count=1024 of="$state"/munge/munge.key status=none
chmod 400 "$state"/munge/munge.key
munged --force --key-file="$state"/munge/munge.key --socket="$state"/munge/socket \
  --pid-file="$state"/munged.pid --log-file="$state"/log/munged.log --seed-file="$state"/munge/seed

# No cgroups (a container may not give them): processes tracked by their parent pid.
cat > "$state"/slurm.conf <<CONF
ClusterName=asmplan-test
SlurmctldHost=$host
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$state/munge/socket
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$state/spool/ctld
SlurmdSpoolDir=$state/spool/d
SlurmctldPidFile=$state/slurmctld.pid
SlurmdPidFile=$state/slurmd.pid
SlurmctldLogFile=$state/log/slurmctld.log
SlurmdLogFile=$state/log/slurmd.log
SlurmctldPort=16817
SlurmdPort=16818
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
MaxArraySize=100001
MaxJobCount=200000
SchedulerParameters=defer_batch
NodeName=$host CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=campaign Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$state"/slurm.conf
slurmctld -f "$SLURM_CONF" -i
slurmd -f "$SLURM_CONF"
for _ in $(seq 100); do
  if sinfo -h -o '%T' 2>/dev/null | grep -Eq '^(idle|mixed|allocated)'; then
    echo "SLURM_CONF=$SLURM_CONF"
    exit 0
  fi
  sleep 0.2
done
echo "slurm-cluster.sh: the node did not become idle; logs in $state/log" >&2
sinfo >&2 || true
tail -n 20 "$state"/log/*.log >&2 || true
stop_daemons
exit 1
