#!/bin/bash
# Submits a gen-data run as a Slurm job array of K shards plus a merge-data job that runs once
# every shard succeeded. Usage:
#   scripts/cluster/submit-slurm.sh SHELFPLAN OUT SCENES SEED K [PER_SCENE] [--wait]
# Prints the two job ids. With --wait, waits for the merge and exits with its status.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
shelfplan=$(realpath "$1") out=$(realpath -m "$2") scenes=$3 seed=$4 shards=$5
per_scene=${6:-20}
wait_flag=()
[[ "${7:-}" == "--wait" ]] && wait_flag=(--wait)
mkdir -p "$out"
export SHELFPLAN=$shelfplan OUT=$out SCENES=$scenes SEED=$seed SHARDS=$shards PER_SCENE=$per_scene
array=$(sbatch --parsable --array="0-$((shards - 1))" --chdir="$out" --export=ALL \
  "$here/gen-data.sbatch")
array=${array%%;*}
echo "gen-data array job $array ($shards shards)"
merge=$(sbatch --parsable --dependency="afterok:$array" --kill-on-invalid-dep=yes \
  --chdir="$out" --export=ALL "${wait_flag[@]}" "$here/merge-data.sbatch")
echo "merge-data job ${merge%%;*}"
