#!/usr/bin/env bash
# A conformance run in N shards with GNU parallel, then their merge: on this machine, or on
# other machines over ssh (give parallel's --sshlogin, e.g. PARALLEL='--sshlogin 4/node1,4/node2',
# with OUT on a folder they all see).
#
# Usage: examples/cluster/parallel-conform.sh N OUT [zbuf conform options...]
#   e.g. examples/cluster/parallel-conform.sh 4 ci-run --filter 'clip/*' --baseline last-good
# Shards go to OUT/shard-K (K from 1), the merged report, results.json and JUnit to OUT/merged.
# The exit status is the merge's: 0 every case passed, 1 a case failed (or, with --baseline,
# regressed), 2 refused: a shard did not finish or is missing (its folder is named).
# ZBUF names the zbuf program (default: zbuf on PATH); JOBS how many shards run at once.
set -euo pipefail
if (($# < 2)); then
  echo "usage: $0 N OUT [zbuf conform options...]" >&2
  exit 2
fi
n=$1 out=$2
shift 2
zbuf=${ZBUF:-zbuf}
# Options that belong to the merge alone; the rest go to every shard.
shard_args=() merge_args=()
while (($#)); do
  case "$1" in
    --baseline | --scores | --gradescope) merge_args+=("$1" "$2"); shift 2 ;;
    --strict) merge_args+=("$1"); shift ;;
    *) shard_args+=("$1"); shift ;;
  esac
done
mkdir -p "$out"
# Every shard runs even when another fails: a shard whose cases fail exits 1, which is a
# verdict for the merge to give, not a reason to stop the others. -q passes each argument
# as one word; {} is the shard number. Each shard draws llvmpipe and softpipe in two
# processes at once: JOBS defaults to half the cores.
status=0
parallel --will-cite -q --halt never -j "${JOBS:-$(( ($(nproc) + 1) / 2 ))}" --tagstring 'shard {}/'"$n" \
  "$zbuf" conform "${shard_args[@]}" --shard "{}/$n" --out "$out/shard-{}" ::: $(seq 1 "$n") || status=$?
# parallel's status is how many shards failed (up to 100); 101 and more are its own errors.
if ((status > 100)); then
  echo "$0: GNU parallel failed (status $status)" >&2
  exit 2
fi
shards=()
for k in $(seq 1 "$n"); do shards+=("$out/shard-$k"); done
# The merge is the verdict: it refuses shards that are not one complete, finished run.
exec "$zbuf" conform --merge "${shards[@]}" --out "$out/merged" --junit "$out/merged/junit.xml" \
  "${merge_args[@]+"${merge_args[@]}"}"
