#!/usr/bin/env bash
# A large povbench sweep as a Slurm job array: one shard per array task,
# then `merge_shards.sh` joins them. Every episode's result depends only on
# the suite, the scenario, the pair and the seed, so the merged report is
# the one a single machine would have written.
#
#   sbatch --array=1-32 scripts/cluster/slurm_sweep.sbatch SUITE.json OUTDIR
#   (or --array=0-31: shard i is task i - first index + 1 either way, so
#   the shard files are shard-1.json .. shard-32.json)
#   # when all tasks are done (or as a dependent job):
#   scripts/cluster/merge_shards.sh OUTDIR 32 OUTDIR/report.json
#
# A task that was preempted or timed out re-runs with the same shard and
# --resume, and completes what its journal does not already hold.
#SBATCH --job-name=povbench
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --output=%x-%A_%a.log
set -euo pipefail
suite=${1:?usage: sbatch --array=1-N slurm_sweep.sbatch SUITE.json OUTDIR}
outdir=${2:?usage: sbatch --array=1-N slurm_sweep.sbatch SUITE.json OUTDIR}
shards=${SLURM_ARRAY_TASK_COUNT:?run as a job array (sbatch --array=1-N)}
# Arrays may start at 0 or 1 (or anywhere): shards count from 1.
shard=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-1} + 1))
if [ "$shard" -lt 1 ] || [ "$shard" -gt "$shards" ]; then
  echo "slurm_sweep.sbatch: array task $SLURM_ARRAY_TASK_ID is not one of" \
       "$shards consecutive indices from ${SLURM_ARRAY_TASK_MIN:-1}" >&2
  exit 2
fi
# POVBENCH: the binary, when it is not this checkout's build/povbench.
povbench=${POVBENCH:-build/povbench}
mkdir -p "$outdir"
$povbench run "$suite" --shard "$shard/$shards" --jobs "${SLURM_CPUS_PER_TASK:-2}" \
  --out "$outdir/shard-$shard.json" --resume --quiet > /dev/null
