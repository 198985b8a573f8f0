#!/usr/bin/env bash
#SBATCH --job-name=hycar-merge
#SBATCH --cpus-per-task=1
# The merge of a hycar batch's shards, once the job array is over:
#
#   sbatch --dependency=afterany:ARRAY_JOB_ID tools/slurm/batch-merge.sbatch -o OUT OUT [DIR...]
#
# runs `hycar merge` with these arguments. afterany rather than afterok: a shard whose runs
# failed exits 1, and the summary should still list those runs; a shard that never finished
# leaves runs missing, which the merge refuses in one line (exit 2) naming them. The hycar
# executable is $HYCAR, else `hycar` on the PATH.
set -euo pipefail
exec "${HYCAR:-hycar}" merge "$@"
