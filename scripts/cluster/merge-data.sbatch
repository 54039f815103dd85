#!/bin/bash
# Runs after the gen-data array (--dependency=afterok:<array job>): checks every shard and writes
# OUT/index.json; exit 2 (the job fails) when a shard is missing, corrupt or from another run.
#SBATCH --job-name=shelfplan-merge-data
#SBATCH --ntasks=1
#SBATCH --output=slurm-merge-data-%j.out
set -euo pipefail
: "${SHELFPLAN:?path of the shelfplan executable}" "${OUT:?output directory}"
exec "$SHELFPLAN" merge-data "$OUT"
