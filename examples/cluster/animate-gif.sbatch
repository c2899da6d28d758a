#!/bin/bash
# The GIF of an animation drawn by animate-array.sbatch, queued afterany: it reads the frames
# the tasks left and fails, naming the first missing frame, when a task did not finish.
#   sbatch --dependency=afterany:JOBID animate-gif.sbatch SCENE KEYS.json -o PATTERN --gif OUT.gif [options]
#SBATCH --job-name=zbuf-gif
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=00:20:00
#SBATCH --output=zbuf-gif-%j.log
set -euo pipefail
exec "${ZBUF:-zbuf}" animate "$@" --gif-from-frames
