#!/usr/bin/env bash
# scripts/trials_slurm.sbatch on a single-node Slurm (Debian's slurm-wlm and
# munge) started here for the test: a 3-task job array, then the merge;
# the rows must be those of the unsharded batch (but for the timings).
# Needs root (the daemons run as root); exits 77 (skipped) otherwise, and
# fails if Slurm is there but does not start or run the array.
#   trials_slurm_test.sh LYNXSTACK SOURCE_DIR
set -euo pipefail
lynxstack=$1
src=$2
if [ "$(id -u)" -ne 0 ]; then
  echo "trials_slurm_test: skipped: starting slurmctld and slurmd needs root" >&2
  exit 77
fi
for tool in slurmctld slurmd sbatch munged; do
  command -v "$tool" >/dev/null || [ -x "/usr/sbin/$tool" ] || {
    echo "trials_slurm_test: $tool is missing (scripts/setup.sh installs slurm-wlm and munge)" >&2
    exit 1
  }
done
tmp=$(mktemp -d)
cleanup() {
  [ -f "$tmp/slurmctld.pid" ] && kill "$(cat "$tmp/slurmctld.pid")" 2>/dev/null || true
  [ -f "$tmp/slurmd.pid" ] && kill "$(cat "$tmp/slurmd.pid")" 2>/dev/null || true
  sleep 1
  rm -rf "$tmp"
}
trap cleanup EXIT
host=$(hostname -s)
mkdir -p "$tmp/state" "$tmp/spool"
cat > "$tmp/slurm.conf" <<CONF
ClusterName=lynxstacktest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$tmp/slurm.conf
# munge: Debian's package makes the key; start the daemon unless it runs.
if ! munge -n >/dev/null 2>&1; then
  mkdir -p /run/munge
  chown munge:munge /run/munge 2>/dev/null || true
  /usr/sbin/munged --force 2>/dev/null || true
  sleep 1
fi
/usr/sbin/slurmctld -f "$SLURM_CONF"
/usr/sbin/slurmd -f "$SLURM_CONF"
for _ in $(seq 1 30); do
  sinfo -h -o %t 2>/dev/null | grep -q idle && break
  sleep 1
done
sinfo -h -o %t | grep -q idle || { echo "trials_slurm_test: the node did not come up" >&2; cat "$tmp"/*.log >&2; exit 1; }

flags="--test intercept --trials 6 --seed 500"
cd "$tmp"
LYNXSTACK=$lynxstack sbatch --wait --quiet --cpus-per-task=1 --array=1-3 \
  "$src/scripts/trials_slurm.sbatch" "$tmp/out" $flags
"$lynxstack" trials merge "$tmp/out/shard1" "$tmp/out/shard2" "$tmp/out/shard3" \
  --out "$tmp/out/merged" >/dev/null
"$lynxstack" trials $flags --jobs 2 --out "$tmp/whole" >/dev/null 2>&1
untimed() { awk -F, -v OFS=, '{ $(NF-3) = ""; $(NF-2) = ""; $(NF-1) = ""; print }' "$1"; }
if ! diff <(untimed "$tmp/whole/trials.csv") <(untimed "$tmp/out/merged/trials.csv"); then
  echo "trials_slurm_test: the merged array differs from the unsharded batch" >&2
  exit 1
fi
echo "trials_slurm_test: a 3-task Slurm array, merged = the unsharded batch (6 trials)"
