#!/usr/bin/env bash
# tools/fuzz.sh TARGET SECONDS: runs one libFuzzer target of tests/fuzz/ (fuzz_dxf, fuzz_ini,
# fuzz_model, fuzz_rawlog, fuzz_grid) for SECONDS on core 1, after configuring and building
# build-asan (clang, -DHYCAR_FUZZ=ON: the ASan and UBSan tree of tools/ci-sanitizers.sh; another
# with HYCAR_FUZZ_BUILD) if needed, and prints its executions per second and the
# coverage reached. The corpus grows in BUILD/corpus/TARGET, outside git; the seeds are
# the matching files of tests/data (and config/, maps/, assimp's test models) each time. A
# finding stops the run with its input in BUILD/findings/TARGET/ and exit status 1; a crash
# inside MRPT or assimp, which the capped readers contain, is listed and the run goes on, and so
# is a timeout inside assimp, which their CPU limit contains (MemoryCap::cpu_seconds).
#
# Memory: the targets call the readers without the capped fork (see tests/fuzz/fuzz_input.h), so
# they refuse an allocation as the cap would, with std::bad_alloc: over 512 MiB at once (ASan's
# max_allocation_size_mb) or past 256 MiB of live heap (tests/sanitize/throwing_new.cpp). libFuzzer
# reports a process past 2 GiB, and an input taking more than 10 s.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=${HYCAR_FUZZ_BUILD:-$root/build-asan}
targets="fuzz_dxf fuzz_ini fuzz_model fuzz_rawlog fuzz_grid"
if [ $# -ne 2 ] || [[ " $targets " != *" $1 "* ]] || ! [[ $2 =~ ^[0-9]+$ ]]; then
  echo "usage: tools/fuzz.sh TARGET SECONDS   (TARGET: $targets)" >&2
  exit 2
fi
target=$1
seconds=$2
# Off core 0, where the rest of the work goes, when there is another (HYCAR_FUZZ_CORE picks one).
if [ "$(nproc)" -gt 1 ]; then
  on_core1() { taskset -c "${HYCAR_FUZZ_CORE:-1}" nice -n 5 "$@"; }
else
  on_core1() { nice -n 5 "$@"; }
fi

if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ on_core1 cmake -S "$root" -B "$build" -DHYCAR_SANITIZE=address,undefined \
    -DHYCAR_FUZZ=ON >/dev/null
fi
on_core1 cmake --build "$build" -j1 --target "$target" fuzz_seeds >/dev/null

# Seeds, made afresh: libFuzzer reads them with the corpus and adds to the corpus only.
seeds=$build/seeds/$target
corpus=$build/corpus/$target
findings=$build/findings/$target
rm -rf "$seeds"
mkdir -p "$seeds" "$corpus" "$findings" "$build/logs"
# Files of these extensions under the given directories, except those of more than 64 KiB:
# every exec would pay for the size, and the small ones reach the same code.
seed_files() {
  local dirs=$1
  shift
  local names=()
  for ext in "$@"; do names+=(-o -iname "*.$ext"); done
  # shellcheck disable=SC2086
  # Not tests/data/fuzz: its files crash inside the libraries or are refused at once.
  find $dirs -path "$root/tests/data/fuzz" -prune -o -type f -size -65k \( -false "${names[@]}" \) \
    -print 2>/dev/null
}
copy_seeds() {
  local n=0
  while read -r f; do
    cp "$f" "$seeds/$n-$(basename "$f")"
    n=$((n + 1))
  done
}
synthetic=$build/seeds/synthetic
on_core1 "$build/bin/fuzz_seeds" "$synthetic"
case $target in
  fuzz_dxf) seed_files "$root/tests/data $root/maps" dxf | copy_seeds ;;
  fuzz_ini) seed_files "$root/tests/data $root/config" ini | copy_seeds ;;
  fuzz_model)
    # fuzz_model reads its first byte as the extension (the order of kExtensions there).
    exts=(obj stl dae off ply 3ds ase ac nff x lwo irr)
    n=0
    for i in "${!exts[@]}"; do
      while read -r f; do
        { printf "\\x$(printf %02x "$i")"; cat "$f"; } >"$seeds/$n-$(basename "$f")"
        n=$((n + 1))
      done < <(seed_files "$root/tests/data $root/maps /usr/share/assimp-testmodels \
                           /usr/share/assimp/models" "${exts[$i]}")
    done
    ;;
  fuzz_rawlog | fuzz_grid)
    if [ $target = fuzz_rawlog ]; then exts=(rawlog rawlog.gz); else
      exts=(gridmap gridmap.gz simplemap simplemap.gz); fi
    while read -r f; do
      case $f in
        *.gz) gzip -dc "$f" >"$seeds/$(basename "$f" .gz)-$RANDOM" ;;
        *) cp "$f" "$seeds/$(basename "$f")-$RANDOM" ;;
      esac
    done < <(seed_files "$root/tests/data $synthetic" "${exts[@]}")
    ;;
esac
echo "$target: $(ls "$seeds" | wc -l) seeds, $(ls "$corpus" | wc -l) inputs in $corpus"

export TMPDIR=/dev/shm
export ASAN_OPTIONS=allocator_may_return_null=1:max_allocation_size_mb=512:detect_leaks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export LSAN_OPTIONS=suppressions=$root/tools/lsan.supp
logs=$build/logs/$target
rm -rf "$logs"
mkdir -p "$logs"

# A crash on a signal inside MRPT or assimp is theirs, and the capped readers contain it: the
# reader's child dies and the file is refused in one line (tests/unit/*/..._fuzz_test.cpp show it
# for each one found). Such a crash ends a libFuzzer process, so the run goes on in a new one,
# from the corpus, until SECONDS are spent; everything else is a finding and ends the run.
contained_crash() {
  grep -qE '^SUMMARY: AddressSanitizer: (SEGV|BUS|FPE|ILL) .*/lib(mrpt-[a-z0-9]+|assimp)\.so' "$1"
}
# And a timeout, or a signal libFuzzer caught (assimp calls abort() on some files), whose innermost
# frame of MRPT's, assimp's or ours (libFuzzer's own, the sanitizers' interceptors, libc's and
# libstdc++'s aside) is theirs: the capped readers' child dies on the signal, or is killed at its
# CPU limit (MemoryCap::cpu_seconds), and the file is refused in one line.
contained_in_library() {
  grep -qE '^SUMMARY: libFuzzer: (timeout|deadly signal)' "$1" || return 1
  awk -v root="$root" '
    /ERROR: libFuzzer: (timeout|deadly signal)/ { on = 1; next }
    on && /^ *#[0-9]+ / {
      if ($0 ~ /fuzzer::|__sanitizer_|__interceptor_/) next
      if ($0 ~ /lib(mrpt-[a-z0-9]+|assimp)\.so/) { whose = "theirs"; exit }
      if (index($0, root) || $0 ~ /bin\/fuzz_/) { whose = "ours"; exit }
    }
    END { exit whose == "theirs" ? 0 : 1 }' "$1"
}
elapsed=0 runs=0 cpu=0 round=0 contained=0
while [ $elapsed -lt "$seconds" ]; do
  round=$((round + 1))
  log=$logs/$round.log
  status=0
  started=$(date +%s)
  # /usr/bin/time's CPU seconds say whether the run had its core to itself.
  on_core1 /usr/bin/time -f '%U %S' -o "$log.time" "$build/bin/$target" "$corpus" "$seeds" \
    -max_total_time=$((seconds - elapsed)) -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$findings/" >"$log" 2>&1 || status=$?
  elapsed=$((elapsed + $(date +%s) - started))
  last() { grep -o "$1 *[0-9]*" "$log" | tail -1 | grep -o '[0-9]*$' || true; }
  runs=$((runs + $(last 'stat::number_of_executed_units:' | grep . || echo 0)))
  cpu=$((cpu + $(awk 'NF == 2 { printf "%.0f", $1 + $2 }' "$log.time" 2>/dev/null | grep . || echo 0)))
  cov=$(last 'cov:')
  ft=$(last 'ft:')
  rss=$(last 'stat::peak_rss_mb:')
  [ $status -eq 0 ] && break
  artifact=$(grep -o 'Test unit written to .*' "$log" | tail -1 | sed 's/.* to //')
  if { contained_crash "$log" || contained_in_library "$log"; } && [ -n "$artifact" ] &&
    [ "$artifact" != "${previous:-}" ]; then
    previous=$artifact
    contained=$((contained + 1))
    # The next process must not start on it again: a seed (assimp's own test models have one)
    # or a corpus file identical to it goes.
    for f in "$seeds"/* "$corpus"/*; do
      if cmp -s "$artifact" "$f"; then rm -f "$f"; fi
    done
    echo "$target: contained in MRPT/assimp: $artifact ($(grep -m1 '^SUMMARY' "$log" |
      cut -c1-100))"
    continue
  fi
  echo "$target: FINDING (libFuzzer exit $status, log $log):" >&2
  grep -E '^(==[0-9]+==ERROR|SUMMARY|.*runtime error|.*uncaught exception|.*Test unit written)' \
    "$log" | head -5 >&2
  exit 1
done
echo "$target: $runs runs in $elapsed s ($cpu CPU s, $round processes), $((runs / (elapsed > 0 ? elapsed : 1)))" \
  "exec/s, cov: ${cov:-?}, ft: ${ft:-?}, corpus $(ls "$corpus" | wc -l), peak RSS ${rss:-?} MB," \
  "$contained contained crashes and timeouts (logs: $logs)"
