# What tools/batch-parallel.sh and tools/batch-slurm.sh share; sourced by them, never run. Each
# defines `fail` (one line on stderr, exit 2) and `here` (its own directory) first.

# The hycar executable: $HYCAR, else `hycar` on the PATH, else build/bin/hycar beside tools/.
find_hycar() {
  if [[ -n ${HYCAR:-} ]]; then
    echo "$HYCAR"
  elif command -v hycar >/dev/null; then
    command -v hycar
  elif [[ -x $here/../build/bin/hycar ]]; then
    echo "$here/../build/bin/hycar"
  else
    fail "no hycar executable: build it (build/bin/hycar) or set HYCAR"
  fi
}

# Each argument NAME=VALUE: the option --NAME must be a whole number >= 1.
check_counts() {
  local v
  for v in "$@"; do
    [[ ${v#*=} =~ ^[1-9][0-9]*$ ]] || fail "--${v%%=*} must be a whole number >= 1, got '${v#*=}'"
  done
}
