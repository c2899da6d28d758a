#!/usr/bin/env bash
# Queues a conformance run on Slurm: an array of N shards, then their merge after all of them.
# Usage: examples/cluster/submit-conform.sh N OUT [zbuf conform options...] [-- merge options...]
#   e.g. examples/cluster/submit-conform.sh 8 /shared/ci/run-42 --filter 'clip/*' -- --baseline /shared/ci/last-good
# Prints the merge's job id; its log and exit status are the run's verdict (conform-merge.sbatch).
# ZBUF names the zbuf program the nodes run (default: zbuf on their PATH).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
if (($# < 2)); then
  echo "usage: $0 N OUT [conform options...] [-- merge options...]" >&2
  exit 2
fi
n=$1 out=$2
shift 2
shard_args=() merge_args=()
while (($#)); do
  if [[ "$1" == -- ]]; then
    shift
    merge_args=("$@")
    break
  fi
  shard_args+=("$1")
  shift
done
mkdir -p "$out"
out=$(cd "$out" && pwd)
env=ALL,OUT=$out,SHARDS=$n,ZBUF=${ZBUF:-zbuf}
array=$(sbatch --parsable --array=1-"$n" --export="$env" --chdir="$out" "$here/conform-array.sbatch" \
  "${shard_args[@]+"${shard_args[@]}"}")
array=${array%%;*}  # "JOBID;CLUSTER" on a federation
sbatch --parsable --dependency=afterany:"$array" --export="$env" --chdir="$out" "$here/conform-merge.sbatch" \
  "${merge_args[@]+"${merge_args[@]}"}"
