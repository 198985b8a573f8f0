#!/usr/bin/env bash
#SBATCH --job-name=hycar-shard
#SBATCH --cpus-per-task=1
# One shard of a hycar batch, as task K of a Slurm job array:
#
#   sbatch --array=1-M tools/slurm/batch-shard.sbatch SCENARIO --runs N --shards M -o OUT [--seed S]
#
# Task K runs `hycar batch SCENARIO --runs N --shard K/M -o OUT --jobs C`, C being the task's
# --cpus-per-task; every other option goes to hycar batch as it is. M is given, not taken from
# the array, so that a lost shard can be submitted again alone (--array=3). OUT must be on a file
# system the nodes share; SCENARIO and OUT are relative to the submission directory. The hycar
# executable is $HYCAR (sbatch passes the environment on), else `hycar` on the PATH. Then
# tools/slurm/batch-merge.sbatch, or submit both with tools/batch-slurm.sh.
set -euo pipefail

: "${SLURM_ARRAY_TASK_ID:?submit it as a job array: sbatch --array=1-M $0 SCENARIO --runs N --shards M -o OUT}"
args=() shards=''
while (($#)); do
  if [[ $1 == --shards ]]; then
    (($# >= 2)) || { echo "batch-shard: --shards needs a value" >&2; exit 2; }
    shards=$2
    shift 2
  else
    args+=("$1")
    shift
  fi
done
[[ -n $shards ]] || { echo "batch-shard: --shards M is needed (the array is --array=1-M)" >&2; exit 2; }
threads=(--jobs "${SLURM_CPUS_PER_TASK:-1}")
for a in "${args[@]}"; do
  [[ $a != --jobs && $a != --jobs=* ]] || threads=()
done
exec "${HYCAR:-hycar}" batch "${args[@]}" "${threads[@]}" --shard "$SLURM_ARRAY_TASK_ID/$shards"
