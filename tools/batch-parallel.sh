#!/usr/bin/env bash
# One hycar batch as M shards run by GNU parallel, then merged: OUT ends up holding what a single
# `hycar batch SCENARIO --runs N -o OUT` would have written, summary.json, summary.csv, REPORT.md
# and the figures byte for byte.
#
#   tools/batch-parallel.sh SCENARIO --runs N --shards M [-o OUT] [--seed S] [--jobs J] [--at-once P]
#
# Shard K (1..M) is `hycar batch SCENARIO --runs N --shard K/M -o OUT --jobs J`: the run indices
# i with i mod M == K-1, into OUT/run-NNN/ with the whole batch's numbering, and its record
# OUT/shard-K-of-M.json. Then `hycar merge -o OUT OUT` writes the summary. Run it again after an
# interruption: finished runs are kept, the rest are run.
#
#   --jobs J      threads per shard (default 1)
#   --at-once P   shards running at the same time (default M)
#   -o OUT        default results/<scenario file's stem>, as hycar batch
#
# The hycar executable is $HYCAR, else `hycar` on the PATH, else build/bin/hycar beside this
# script. GNU parallel reads its own options from $PARALLEL too, e.g.
# PARALLEL='-S 2/node1,2/node2 --workdir .' spreads the shards over machines that share OUT and
# have hycar at the same path.
#
# Exit status: 0; 1 when some runs failed (the summary lists them, as hycar batch does); 2 for
# bad input (a usage error, a scenario the shards refused, a merge refused).
set -euo pipefail

me=batch-parallel
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

usage() {
  echo "usage: $0 SCENARIO --runs N --shards M [-o OUT] [--seed S] [--jobs J] [--at-once P]" >&2
  exit 2
}
fail() {
  echo "$me: $*" >&2
  exit 2
}
# shellcheck source=batch-common.sh
source "$here/batch-common.sh"

scenario='' runs='' shards='' out='' seed='' jobs=1 at_once=''
while (($#)); do
  opt=$1
  case $opt in
    -h | --help)
      sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'
      exit 0
      ;;
    --runs | --shards | -o | --out | --seed | --jobs | --at-once)
      (($# >= 2)) || fail "$opt needs a value"
      case $opt in
        --runs) runs=$2 ;;
        --shards) shards=$2 ;;
        -o | --out) out=$2 ;;
        --seed) seed=$2 ;;
        --jobs) jobs=$2 ;;
        --at-once) at_once=$2 ;;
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
[[ -n $scenario && -n $runs && -n $shards ]] || usage
check_counts "runs=$runs" "shards=$shards" "jobs=$jobs" ${at_once:+"at-once=$at_once"}
[[ -n $out ]] || out=results/$(basename "${scenario%.*}")

hycar=$(find_hycar)
# moreutils ships another `parallel`, with other options.
parallel --version 2>/dev/null | grep -q '^GNU parallel' ||
  fail "GNU parallel is not installed (tools/install-deps.sh installs Debian's 'parallel')"

seed_args=()
[[ -z $seed ]] || seed_args=(--seed "$seed")
shard_names=()
for ((k = 1; k <= shards; ++k)); do
  shard_names+=("$k/$shards")
done

joblog=$(mktemp)
trap 'rm -f "$joblog"' EXIT
shards_status=0
parallel --will-cite --quote --halt never --jobs "${at_once:-$shards}" --joblog "$joblog" \
  "$hycar" batch "$scenario" --runs "$runs" --jobs "$jobs" "${seed_args[@]}" --shard '{}' \
  -o "$out" ::: "${shard_names[@]}" || shards_status=$?

# A shard that exits 2 refused its input (the scenario, the output directory): every shard then
# does, and there is nothing to merge.
if awk 'NR > 1 && $7 == 2 { found = 1 } END { exit !found }' "$joblog"; then
  fail "the shards refused their input (above); nothing merged"
fi

merge_status=0
"$hycar" merge -o "$out" "$out" || merge_status=$?
if ((merge_status != 0)); then
  exit "$merge_status"
fi
# The merge's summary lists failed runs; a shard that died otherwise is a failure too.
((shards_status == 0)) || exit 1
