#!/bin/bash
# Opt-in end-to-end test of the Slurm path on a one-node cluster on localhost (as root; Debian
# slurm-wlm + munge, see ../shared/DEPENDENCIES.md): starts munged (if not running), slurmctld and
# slurmd with a private slurm.conf, submits a gen-data run as a job array over 4 shards plus the
# dependent merge-data job (submit-slurm.sh), waits, then makes the same run locally
# (`gen-data --shards 4 --jobs 2`) and checks that every shard is byte-identical. Stops the
# daemons it started. Prints the measured times. Not part of CI (needs root and ~1-2 minutes).
#
#   bash scripts/cluster/test-slurm-local.sh [build/bin/shelfplan] [SCENES] [PER_SCENE]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
shelfplan=$(realpath "${1:-$root/build/bin/shelfplan}")
scenes=${2:-4} per_scene=${3:-3} seed=20261215 shards=4
[[ $(id -u) == 0 ]] || { echo "test-slurm-local: run as root (slurmd needs it)" >&2; exit 2; }
for b in munged slurmctld slurmd sbatch sinfo; do
  command -v "$b" > /dev/null || { echo "test-slurm-local: $b missing (apt-get install slurm-wlm munge)" >&2; exit 2; }
done
[[ -x "$shelfplan" ]] || { echo "test-slurm-local: no executable $shelfplan" >&2; exit 2; }

work=$(mktemp -d /tmp/shelfplan-slurm.XXXXXX)
started_munge=0
cleanup() {
  for pidfile in "$work/slurmd.pid" "$work/slurmctld.pid"; do
    [[ -s "$pidfile" ]] && kill "$(cat "$pidfile")" 2> /dev/null || true
  done
  sleep 1
  if [[ $started_munge == 1 && -s /run/munge/munged.pid ]]; then
    kill "$(cat /run/munge/munged.pid)" 2> /dev/null || true
  fi
  [[ "${KEEP:-0}" == 1 ]] || rm -rf "$work"
}
trap cleanup EXIT

if ! munge -n 2> /dev/null | unmunge > /dev/null 2>&1; then
  mkdir -p /run/munge && chown munge:munge /run/munge
  su -s /bin/sh munge -c /usr/sbin/munged
  started_munge=1
  sleep 1
fi
munge -n | unmunge > /dev/null

mkdir -p "$work/state" "$work/spool"
cat > "$work/slurm.conf" << CONF
ClusterName=shelfplan-local
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
NodeName=localhost CPUs=2 State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
t0=$(date +%s.%N)
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF" -N localhost
for _ in $(seq 60); do
  sinfo -h -N -o %t 2> /dev/null | grep -q idle && break
  sleep 0.5
done
sinfo -h -N -o %t | grep -q idle || { echo "test-slurm-local: node not idle:" >&2; sinfo >&2; cat "$work/slurmd.log" >&2; exit 1; }
t1=$(date +%s.%N)
echo "cluster up in $(echo "$t1 - $t0" | bc) s"

"$root/scripts/cluster/submit-slurm.sh" "$shelfplan" "$work/slurm-out" "$scenes" "$seed" "$shards" \
  "$per_scene" --wait
t2=$(date +%s.%N)
echo "slurm: array of $shards shards + merge-data in $(echo "$t2 - $t1" | bc) s"
[[ -s "$work/slurm-out/index.json" ]] || { echo "test-slurm-local: no index.json" >&2; cat "$work"/slurm-out/slurm-*.out >&2; exit 1; }

"$shelfplan" gen-data --quiet --out "$work/local-out" --scenes "$scenes" --seed "$seed" \
  --shards "$shards" --per-scene "$per_scene" --jobs 2 > /dev/null
t3=$(date +%s.%N)
echo "local: gen-data --jobs 2 in $(echo "$t3 - $t2" | bc) s"
for i in $(seq 0 $((shards - 1))); do
  f=$(printf "shard-%05d-of-%05d.h5" "$i" "$shards")
  cmp "$work/slurm-out/$f" "$work/local-out/$f" || { echo "test-slurm-local: $f differs" >&2; exit 1; }
done
echo "test-slurm-local: PASS ($shards shards byte-identical, $(grep -o '"executions": *[0-9]*' "$work/slurm-out/index.json" | head -1)); total $(echo "$t3 - $t0" | bc) s"
