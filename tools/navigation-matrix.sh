#!/usr/bin/env bash
# Runs every cell of the navigation matrix (config/navigation/matrix/*.ini but the robot-*.ini
# they include) with hycar batch and prints one report row per cell: a robot in a building,
# touring its goals at derived defaults. Cells on plans of ../shared/floorplans are skipped, and
# said so, when the corpus is not beside the clone. Exits 1 when a cell misses its [expect], 77
# when every cell was skipped. Each cell's runs are made afresh in OUT/CELL.
# Usage: tools/navigation-matrix.sh [RUNS (10)] [JOBS (2)] [OUT (results/matrix)]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
runs=${1:-10}
jobs=${2:-2}
out=${3:-results/matrix}
hycar=${HYCAR:-$root/build/bin/hycar}
mkdir -p "$out"
status=0
ran=0
for cell in "$root"/config/navigation/matrix/*.ini; do
  name=$(basename "$cell" .ini)
  [[ $name == robot-* ]] && continue
  map=$(sed -n 's/^map = //p' "$cell" | head -1)
  if [[ -n $map && ! -e $(dirname "$cell")/$map ]]; then
    echo "$name: skipped, $map is not here"
    continue
  fi
  ran=$((ran + 1))
  # Afresh: hycar batch would resume the runs a previous matrix left there.
  rm -rf "${out:?}/$name"
  if ! "$hycar" batch "$cell" --runs "$runs" --jobs "$jobs" -o "$out/$name" >"$out-$name.log" 2>&1; then
    status=1
  fi
  row=$(grep -m1 '^| [0-9]' "$out/$name/REPORT.md" || echo "| (no report: see $out-$name.log) |")
  echo "$name $row"
done
if [[ $ran == 0 ]]; then
  exit 77
fi
exit $status
