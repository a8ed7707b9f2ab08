#!/usr/bin/env bash
# The core and io unit tests built with clang, AddressSanitizer and UndefinedBehaviorSanitizer
# (test/fuzz/CMakeLists.txt with FEDEM_SANITIZED_TESTS), the engine at x86-64-v3 where the CPU runs
# it (the copy the loader gives such CPUs), and run: any sanitizer report fails its test. Prints
# how many tests of each passed and which failed. Usage: scripts/sanitize.sh [GTEST_FILTER]
set -eo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
level=x86-64
grep -qw avx2 /proc/cpuinfo && grep -qw fma /proc/cpuinfo && level=x86-64-v3
build=$FEDEM_WS/build/sanitized_$level
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); $(clang++ --version | head -1); engine $level"
cmake -S "$FEDEM_ROOT/test/fuzz" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DFEDEM_SANITIZED_TESTS=ON \
  -DFEDEM_LEVEL=$level > "$build.configure.log" 2>&1 || { tail -20 "$build.configure.log"; exit 1; }
cmake --build "$build" -j "$(nproc)" --target sanitized_test_core sanitized_test_io > "$build.log" 2>&1 ||
  { grep -m20 -B2 -A8 error "$build.log"; exit 1; }
# Each suite runs as one gtest shard per core, all at once; a shard's log is test_SUITE.SHARD.log.
shards=$(nproc)
bad=0
for suite in core io; do
  start=$(date +%s)
  rm -f "$build/test_$suite".*.log
  pids=()
  for ((k = 0; k < shards; ++k)); do
    (cd "$FEDEM_ROOT" && GTEST_TOTAL_SHARDS=$shards GTEST_SHARD_INDEX=$k ASAN_OPTIONS=detect_leaks=1:halt_on_error=1 \
      LSAN_OPTIONS=suppressions="$FEDEM_ROOT/test/fuzz/lsan.supp" UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
      "$build/sanitized_test_$suite" --gtest_filter="${1:-*}" > "$build/test_$suite.$k.log" 2>&1) &
    pids+=($!)
  done
  rc=0
  for pid in "${pids[@]}"; do wait "$pid" || rc=$?; done
  logs=("$build/test_$suite".*.log)
  passed=$(cat "${logs[@]}" | awk '/^\[  PASSED  \]/ { n += $4 } END { print n + 0 }')
  failed=$(cat "${logs[@]}" | grep -h '^\[  FAILED  \] [A-Za-z]' | grep -v ' listed below' | sort -u || true)
  echo "test_$suite: exit $rc in $(($(date +%s) - start)) s on $shards shards; $passed tests passed${failed:+; failed:}"
  [[ -n $failed ]] && echo "$failed"
  grep -h -m3 -A12 "ERROR: AddressSanitizer\|runtime error\|ERROR: LeakSanitizer" "${logs[@]}" || true
  [[ $rc == 0 ]] || bad=1
done
exit $bad
