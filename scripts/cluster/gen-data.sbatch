#!/bin/bash
# Slurm job array: one array task per shard of a `shelfplan gen-data` run (docs/data.md).
#
#   sbatch --array=0-$((K-1)) --export=ALL,SHELFPLAN=build/bin/shelfplan,OUT=data/train,\
#          SCENES=1000,SEED=1,SHARDS=$K,PER_SCENE=20 scripts/cluster/gen-data.sbatch
#
# or scripts/cluster/submit-slurm.sh, which also queues merge-data after the array. Every task
# writes only its own shard (complete or absent), so a failed or preempted task is simply run
# again (`sbatch --array=<its id> ...`): the shards already there are kept.
#SBATCH --job-name=shelfplan-gen-data
#SBATCH --cpus-per-task=1
#SBATCH --ntasks=1
#SBATCH --output=slurm-gen-data-%A_%a.out
set -euo pipefail
: "${SHELFPLAN:?path of the shelfplan executable}" "${OUT:?output directory}"
: "${SCENES:?scenes of the whole run}" "${SEED:?seed}"
: "${SLURM_ARRAY_TASK_ID:?run this as a job array (sbatch --array=0-K-1)}"
SHARDS=${SHARDS:-${SLURM_ARRAY_TASK_COUNT}}
PER_SCENE=${PER_SCENE:-20}
exec "$SHELFPLAN" gen-data --quiet --out "$OUT" --scenes "$SCENES" --seed "$SEED" \
  --shard "${SLURM_ARRAY_TASK_ID}/${SHARDS}" --per-scene "$PER_SCENE" ${GEN_DATA_ARGS:-}
