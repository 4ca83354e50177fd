#!/usr/bin/env bash
# One shard of a `lynxstack trials` batch per task of a Slurm job array.
#
#   sbatch --array=1-N scripts/trials_slurm.sbatch OUT TRIALS_FLAGS...
#
# Task K (of the N in the array; the array must be 1-N) runs shard K/N with
# one worker per CPU Slurm gives it, into OUT/shardK. When every task is
# done, join the shards (docs/TRIALS.md has the dependent job that does it):
#
#   lynxstack trials merge OUT/shard* --out OUT/merged
#
# LYNXSTACK names the binary (default: build/bin/lynxstack under the
# directory sbatch was called from).
#SBATCH --job-name=lynxstack-trials
#SBATCH --cpus-per-task=2
#SBATCH --output=lynxstack-trials-%A_%a.out
set -euo pipefail
if [ $# -lt 2 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "trials_slurm.sbatch: usage: sbatch --array=1-N $0 OUT TRIALS_FLAGS..." >&2
  exit 2
fi
out=$1
shift
k=$SLURM_ARRAY_TASK_ID
n=${SLURM_ARRAY_TASK_COUNT:?not a job array}
if [ "${SLURM_ARRAY_TASK_MIN:-1}" != 1 ] || [ "${SLURM_ARRAY_TASK_MAX:-$n}" != "$n" ]; then
  echo "trials_slurm.sbatch: the array must be 1-N (got ${SLURM_ARRAY_TASK_MIN}-${SLURM_ARRAY_TASK_MAX})" >&2
  exit 2
fi
exec "${LYNXSTACK:-${SLURM_SUBMIT_DIR:-.}/build/bin/lynxstack}" trials "$@" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --shard "$k/$n" --out "$out/shard$k"
