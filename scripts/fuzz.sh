#!/usr/bin/env bash
# The readers of outside data under libFuzzer with AddressSanitizer and UndefinedBehaviorSanitizer
# (test/fuzz), SECONDS each (default 300): the longer run behind docs/testing.md's fuzzing figures;
# ctest fuzz_readers runs the same for seconds. Any crash, leak, hang or out-of-memory fails, naming
# the input it kept (add it to test/fuzz/regressions/<harness>/ with the fix).
# Each run draws its own random seed (FEDEM_FUZZ_SEED_VALUE=N repeats one). Usage: scripts/fuzz.sh [SECONDS]
set -eo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); $(clang++ --version | head -1)"
FEDEM_FUZZ_SEED_VALUE=${FEDEM_FUZZ_SEED_VALUE:-0} bash "$FEDEM_ROOT/test/check_fuzz.sh" "$FEDEM_ROOT" "$FEDEM_WS/build/fuzz_long" "${1:-300}" \
  "$FEDEM_WS/devel/lib/fedem_terramechanics/make_bed"
