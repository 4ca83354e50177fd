#!/usr/bin/env bash
# The GNU parallel example of docs/TRIALS.md, run as written there (on this
# host; --sshloginfile spreads the same command over hosts): four shards,
# merged, give the rows of the unsharded batch (but for the timings).
#   trials_parallel_test.sh LYNXSTACK
set -euo pipefail
lynxstack=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
flags="--test intercept --trials 10 --seed 300"

parallel --will-cite --halt now,fail=1 \
  "$lynxstack" trials $flags --jobs 1 --shard {}/4 --out out/shard{} ::: 1 2 3 4 >/dev/null
"$lynxstack" trials merge out/shard1 out/shard2 out/shard3 out/shard4 --out out/merged >/dev/null

"$lynxstack" trials $flags --jobs 2 --out whole >/dev/null 2>&1
# Every column but the three timings (planner_ms_median, planner_ms_max,
# wall_time_s) before the message.
untimed() { awk -F, -v OFS=, '{ $(NF-3) = ""; $(NF-2) = ""; $(NF-1) = ""; print }' "$1"; }
if ! diff <(untimed whole/trials.csv) <(untimed out/merged/trials.csv); then
  echo "trials_parallel_test: the merged shards differ from the unsharded batch" >&2
  exit 1
fi
[ "$(wc -l < whole/trials.csv)" -eq 11 ] || { echo "trials_parallel_test: not 10 rows" >&2; exit 1; }
echo "trials_parallel_test: 4 shards under GNU parallel, merged = the unsharded batch (10 trials)"
