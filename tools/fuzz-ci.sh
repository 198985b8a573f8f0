#!/usr/bin/env bash
# tools/fuzz-ci.sh SECONDS_PER_TARGET: runs every fuzz target for the given time with tools/fuzz.sh
# (which builds them if needed), one after another; fails if any of them finds a crash, a hang, a
# leak or a memory blow-up (its input is then in BUILD/findings/TARGET/).
set -uo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
if [ $# -ne 1 ] || ! [[ $1 =~ ^[0-9]+$ ]]; then
  echo "usage: tools/fuzz-ci.sh SECONDS_PER_TARGET" >&2
  exit 2
fi
failed=()
for target in fuzz_dxf fuzz_ini fuzz_model fuzz_rawlog fuzz_grid; do
  "$root/tools/fuzz.sh" "$target" "$1" || failed+=("$target")
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz-ci: findings in ${failed[*]}" >&2
  exit 1
fi
echo "fuzz-ci: no findings"
