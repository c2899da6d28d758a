#!/bin/bash
# The merge of a conformance run's shards (conform-array.sbatch), queued after the array with
# --dependency=afterany so that it runs whether shards passed, failed or died; it is the
# verdict: exit 0 every case passed, 1 a case failed (with --baseline: regressed), 2 refused
# (a shard that did not finish or is missing, named). submit-conform.sh queues it.
#   sbatch --dependency=afterany:JOBID --export=ALL,OUT=...,SHARDS=N conform-merge.sbatch [merge options]
#SBATCH --job-name=zbuf-merge
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=00:20:00
#SBATCH --output=zbuf-merge-%j.log
set -euo pipefail
: "${OUT:?set OUT to the array's folder}" "${SHARDS:?set SHARDS to the array's N}"
ZBUF=${ZBUF:-zbuf}
shards=()
for k in $(seq 1 "$SHARDS"); do shards+=("$OUT/shard-$k"); done
exec "$ZBUF" conform --merge "${shards[@]}" --out "$OUT/merged" --junit "$OUT/merged/junit.xml" "$@"
