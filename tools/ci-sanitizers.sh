#!/usr/bin/env bash
# The sanitizer half of CI (issue 14), after the README's test command: the unit tests under
# AddressSanitizer and UndefinedBehaviorSanitizer, every fuzz target for a short time in the same
# tree, the multithreaded tests under ThreadSanitizer. Both trees are built by clang, which
# compiles the CGAL-heavy files in half the time gcc takes, at -O1 with line tables
# (CMakeLists.txt). Any report or finding fails the run.
#   tools/ci-sanitizers.sh [asan|fuzz|tsan]...   (default: all three; fuzz needs asan's tree)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
jobs=${JOBS:-2}
export CC=${CC_SANITIZE:-clang} CXX=${CXX_SANITIZE:-clang++}

stage() { printf '== %s (%s)\n' "$1" "$(date +%T)"; }

asan() {
  stage "AddressSanitizer + UndefinedBehaviorSanitizer: build"
  # With the fuzz targets, which the fuzz stage runs: one ASan tree for both.
  cmake -S . -B build-asan -DHYCAR_SANITIZE=address,undefined -DHYCAR_FUZZ=ON >/dev/null
  cmake --build build-asan -j"$jobs" --target hycar_tests fuzz_dxf fuzz_ini fuzz_model fuzz_rawlog \
    fuzz_grid fuzz_seeds
  stage "AddressSanitizer + UndefinedBehaviorSanitizer: the unit tests"
  # In two processes of the test binary, each given every other test case by name, rather than
  # one ctest entry per case: an instrumented binary takes a second to start, which over 480
  # cases cost eight minutes. Catch reads ',', '[' and ']' in a name as syntax unless escaped.
  local list=$root/build-asan/test-names
  # Catch2 2.13 exits with the number of cases it listed, so the status says nothing; an empty
  # list does.
  { build-asan/bin/hycar_tests --list-test-names-only || true; } | grep -v '^$' |
    sed 's/\([],[]\)/\\\1/g' >"$list"
  [ -s "$list" ] || { echo "ci-sanitizers: the ASan test binary listed no test case" >&2; return 1; }
  awk 'NR % 2 == 1' "$list" >"$list-1"
  awk 'NR % 2 == 0' "$list" >"$list-2"
  # allocator_may_return_null: the memory-cap tests make allocations fail on purpose, in a
  # child whose address space is capped; malloc must return null there, which
  # tests/sanitize/throwing_new.cpp turns into std::bad_alloc, as without ASan. The
  # suppressions name third-party code only.
  export ASAN_OPTIONS="allocator_may_return_null=1:detect_leaks=1"
  export LSAN_OPTIONS="suppressions=$root/tools/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$root/tools/ubsan.supp"
  # From the directory ctest runs them in, as their relative paths expect.
  (cd build-asan/tests && ../bin/hycar_tests -f "$list-1" --order decl >"$root/build-asan/tests-1.log" 2>&1) &
  local first=$!
  local status=0
  (cd build-asan/tests && ../bin/hycar_tests -f "$list-2" --order decl >"$root/build-asan/tests-2.log" 2>&1) ||
    status=1
  wait "$first" || status=1
  for half in 1 2; do
    tail -n 3 "build-asan/tests-$half.log"
  done
  if [ "$status" -ne 0 ]; then
    grep -h -B2 -A30 "FAILED\|ERROR: \|runtime error" build-asan/tests-1.log build-asan/tests-2.log | head -n 200
    return 1
  fi
}

fuzz() {
  stage "fuzzing: every target for ${FUZZ_SECONDS:-20} s"
  HYCAR_FUZZ_BUILD=$root/build-asan ./tools/fuzz-ci.sh "${FUZZ_SECONDS:-20}"
}

tsan() {
  stage "ThreadSanitizer: build"
  cmake -S . -B build-tsan -DHYCAR_SANITIZE=thread >/dev/null
  cmake --build build-tsan -j"$jobs" --target hycar_thread_tests
  stage "ThreadSanitizer: the multithreaded tests"
  # suppress_equal_addresses=0: TSan's duplicate check otherwise slows these runs to a crawl.
  TSAN_OPTIONS="suppressions=$root/tools/tsan.supp:suppress_equal_addresses=0:halt_on_error=1" \
    build-tsan/bin/hycar_thread_tests
}

for what in "${@:-asan fuzz tsan}"; do
  for w in $what; do
    "$w"
  done
done
stage "sanitizers clean"
