#!/usr/bin/env bash
# The same sweep with GNU parallel on one or more machines (--sshlogin):
# N shards, each on 2 cores, then one merge.
# Usage: scripts/cluster/parallel_sweep.sh SUITE.json OUTDIR N [parallel options]
set -euo pipefail
# The binary of this checkout, so that it runs from any directory.
povbench="$(cd "$(dirname "$0")/../.." && pwd)/build/povbench"
suite=${1:?usage: parallel_sweep.sh SUITE.json OUTDIR N}
outdir=${2:?usage: parallel_sweep.sh SUITE.json OUTDIR N}
shards=${3:?usage: parallel_sweep.sh SUITE.json OUTDIR N}
shift 3
mkdir -p "$outdir"
seq 1 "$shards" | parallel "$@" \
  "$povbench" run "$suite" --shard {}/"$shards" --jobs 2 \
  --out "$outdir/shard-{}.json" --resume --quiet '>' /dev/null
"$(dirname "$0")/merge_shards.sh" "$outdir" "$shards" "$outdir/report.json"
