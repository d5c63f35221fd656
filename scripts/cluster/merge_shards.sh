#!/usr/bin/env bash
# Joins the shard reports of a sweep into one report and prints its table.
# Usage: scripts/cluster/merge_shards.sh OUTDIR N MERGED.json
set -euo pipefail
# The binary of this checkout, so that it runs from any directory.
povbench="$(cd "$(dirname "$0")/../.." && pwd)/build/povbench"
outdir=${1:?usage: merge_shards.sh OUTDIR N MERGED.json}
shards=${2:?usage: merge_shards.sh OUTDIR N MERGED.json}
merged=${3:?usage: merge_shards.sh OUTDIR N MERGED.json}
parts=()
for i in $(seq 1 "$shards"); do
  part="$outdir/shard-$i.json"
  [ -f "$part" ] || { echo "missing $part: run or resume that shard first" >&2; exit 2; }
  parts+=("$part")
done
"$povbench" merge --out "$merged" "${parts[@]}"
"$povbench" table "$merged"
