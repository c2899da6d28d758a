#!/bin/bash
# One shard of a conformance run per Slurm array task. Submit it with submit-conform.sh, which
# also queues the merge, or by hand:
#   sbatch --array=1-8 --export=ALL,OUT=$PWD/ci-run examples/cluster/conform-array.sbatch [conform options]
# Shards count from 1: task K of --array=1-N runs --shard K/N into OUT/shard-K (OUT on a
# folder every node and the merge job see). A shard whose cases fail exits 1 and Slurm marks
# the task FAILED; that is a verdict, which the merge (queued afterany, not afterok) gives.
# For a class: pass --candidates ROSTER --shard-by candidates (each task grades every N-th
# student on every case).
#SBATCH --job-name=zbuf-conform
#SBATCH --cpus-per-task=2
#SBATCH --mem-per-cpu=2G
#SBATCH --time=01:00:00
#SBATCH --output=zbuf-conform-%A_%a.log
# Two CPUs: a shard draws the reference with llvmpipe and softpipe in two processes at once.
set -euo pipefail
: "${OUT:?set OUT to a folder every node sees (sbatch --export=ALL,OUT=...)}"
ZBUF=${ZBUF:-zbuf}
if [[ -z "${SLURM_ARRAY_TASK_ID:-}" ]]; then
  echo "conform-array.sbatch: not an array task; submit it with sbatch --array=1-N" >&2
  exit 2
fi
if [[ "${SLURM_ARRAY_TASK_MIN:-1}" != 1 ]]; then
  echo "conform-array.sbatch: shards count from 1; submit --array=1-N, not --array=${SLURM_ARRAY_TASK_MIN}-..." >&2
  exit 2
fi
k=$SLURM_ARRAY_TASK_ID
n=${SLURM_ARRAY_TASK_COUNT:?}
exec "$ZBUF" conform "$@" --shard "$k/$n" --out "$OUT/shard-$k"
