#!/bin/bash
# One slice of an animation's frames per Slurm array task; submit-animate.sh queues it and the
# GIF after it. Task K of --array=1-N draws --shard K/N (contiguous frames) into the -o
# pattern given (on a folder every node sees); every frame is the same bytes whichever task
# draws it, so the frames of the array are those of one unsharded run.
#   sbatch --array=1-8 animate-array.sbatch SCENE KEYS.json -o /shared/frames/frame-%04d.png [options]
#SBATCH --job-name=zbuf-animate
#SBATCH --cpus-per-task=2
#SBATCH --mem-per-cpu=2G
#SBATCH --time=02:00:00
#SBATCH --output=zbuf-animate-%A_%a.log
set -euo pipefail
ZBUF=${ZBUF:-zbuf}
if [[ -z "${SLURM_ARRAY_TASK_ID:-}" ]]; then
  echo "animate-array.sbatch: not an array task; submit it with sbatch --array=1-N" >&2
  exit 2
fi
if [[ "${SLURM_ARRAY_TASK_MIN:-1}" != 1 ]]; then
  echo "animate-array.sbatch: shards count from 1; submit --array=1-N, not --array=${SLURM_ARRAY_TASK_MIN}-..." >&2
  exit 2
fi
exec "$ZBUF" animate "$@" --shard "$SLURM_ARRAY_TASK_ID/${SLURM_ARRAY_TASK_COUNT:?}"
