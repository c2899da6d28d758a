#!/usr/bin/env bash
# Queues an animation on Slurm: an array of N tasks drawing its frames, then its GIF.
# Usage: examples/cluster/submit-animate.sh N OUT SCENE KEYS.json [zbuf animate options...]
#   e.g. examples/cluster/submit-animate.sh 8 /shared/anim examples/table.sc examples/table-animation.json --samples 16
# The frames go to OUT/frames/frame-%04d.png and the GIF to OUT/animation.gif; the logs to OUT.
# Prints the GIF job's id; its exit status says whether every frame was drawn.
# ZBUF names the zbuf program the nodes run (default: zbuf on their PATH).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
if (($# < 4)); then
  echo "usage: $0 N OUT SCENE KEYS.json [zbuf animate options...]" >&2
  exit 2
fi
n=$1 out=$2 scene=$3 keys=$4
shift 4
mkdir -p "$out/frames"
out=$(cd "$out" && pwd)
scene=$(cd "$(dirname "$scene")" && pwd)/$(basename "$scene")
keys=$(cd "$(dirname "$keys")" && pwd)/$(basename "$keys")
env=ALL,ZBUF=${ZBUF:-zbuf}
array=$(sbatch --parsable --array=1-"$n" --export="$env" --chdir="$out" "$here/animate-array.sbatch" \
  "$scene" "$keys" -o "$out/frames/frame-%04d.png" -q "$@")
array=${array%%;*}
sbatch --parsable --dependency=afterany:"$array" --export="$env" --chdir="$out" "$here/animate-gif.sbatch" \
  "$scene" "$keys" -o "$out/frames/frame-%04d.png" --gif "$out/animation.gif" "$@"
