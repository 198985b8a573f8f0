#!/usr/bin/env bash
# One hycar batch on a Slurm cluster: a job array of M shards, then a merge job that waits for
# the whole array. OUT ends up holding what a single `hycar batch SCENARIO --runs N -o OUT`
# would have written, summary.json, summary.csv, REPORT.md and the figures byte for byte.
#
#   tools/batch-slurm.sh SCENARIO --runs N --shards M [-o OUT] [--seed S] [--jobs J] [--wait]
#                        [-- SBATCH_OPTION...]
#
# It submits
#   sbatch --array=1-M --cpus-per-task=J tools/slurm/batch-shard.sbatch SCENARIO --runs N --shards M -o OUT
#   sbatch --dependency=afterany:ARRAY tools/slurm/batch-merge.sbatch -o OUT OUT
# with the SBATCH_OPTIONs given after `--` on both (--partition, --time, --output, ...). Each task
# K runs `hycar batch ... --shard K/M -o OUT --jobs J`; all write into OUT, which must be on a file
# system the nodes share. The jobs run in the submission directory, so relative paths stay as
# given. A shard lost on the way can be submitted again alone (sbatch --array=K ...), then the
# merge.
#
#   --jobs J   threads per shard, its --cpus-per-task (default 1)
#   --wait     return when the merge job has ended, with its exit status
#   -o OUT     default results/<scenario file's stem>, as hycar batch
#
# The hycar executable is $HYCAR, else `hycar` on the PATH, else build/bin/hycar beside this
# script; the jobs get it through the environment, which sbatch passes on.
set -euo pipefail

me=batch-slurm
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

fail() {
  echo "$me: $*" >&2
  exit 2
}
# shellcheck source=batch-common.sh
source "$here/batch-common.sh"

scenario='' runs='' shards='' out='' seed='' jobs=1 wait=0 sbatch_opts=()
while (($#)); do
  opt=$1
  case $opt in
    -h | --help)
      sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'
      exit 0
      ;;
    --)
      shift
      sbatch_opts=("$@")
      break
      ;;
    --wait)
      wait=1
      shift
      ;;
    --runs | --shards | -o | --out | --seed | --jobs)
      (($# >= 2)) || fail "$opt needs a value"
      case $opt in
        --runs) runs=$2 ;;
        --shards) shards=$2 ;;
        -o | --out) out=$2 ;;
        --seed) seed=$2 ;;
        --jobs) jobs=$2 ;;
      esac
      shift 2
      ;;
    -*) fail "unknown option $opt (see --help)" ;;
    *)
      [[ -z $scenario ]] || fail "one scenario only: '$scenario', then '$opt'"
      scenario=$opt
      shift
      ;;
  esac
done
[[ -n $scenario && -n $runs && -n $shards ]] ||
  fail "usage: $0 SCENARIO --runs N --shards M [-o OUT] [--seed S] [--jobs J] [--wait] [-- SBATCH_OPTION...]"
check_counts "runs=$runs" "shards=$shards" "jobs=$jobs"
[[ -n $out ]] || out=results/$(basename "${scenario%.*}")
command -v sbatch >/dev/null || fail "no sbatch: this needs a Slurm cluster's client tools"

HYCAR=$(find_hycar)
export HYCAR

batch_args=("$scenario" --runs "$runs" --shards "$shards" -o "$out" --jobs "$jobs")
[[ -z $seed ]] || batch_args+=(--seed "$seed")

array=$(sbatch --parsable --array="1-$shards" --cpus-per-task="$jobs" "${sbatch_opts[@]}" \
  "$here/slurm/batch-shard.sbatch" "${batch_args[@]}")
array=${array%%;*}  # "ID;cluster" on a multi-cluster setup
echo "$me: shards 1-$shards of $scenario: job array $array"

merge_opts=(--parsable --dependency="afterany:$array")
((wait == 0)) || merge_opts+=(--wait)
status=0
merge=$(sbatch "${merge_opts[@]}" "${sbatch_opts[@]}" "$here/slurm/batch-merge.sbatch" \
  -o "$out" "$out") || status=$?
echo "$me: merge: job ${merge%%;*} -> $out/summary.json"
exit "$status"
