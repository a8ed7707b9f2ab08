#!/usr/bin/env bash
# Every build of the engine this CPU runs (the core library's x86-64 levels, CMakeLists.txt): the
# loader picks the expected one, its vector kernels pass their unit tests, and a bed stepped with it
# ends where the scalar build's does, to within rounding (the builds contract a*b+c into fused
# multiply-adds differently, so they agree to rounding, not bit for bit). A level the CPU cannot run
# is skipped with a message.
# Usage: check_engine_levels.sh LIB_DIR DEM_BENCHMARK TEST_CORE WORK_DIR
set -euo pipefail
lib=$1 bench=$2 test_core=$3 work=$4
mkdir -p "$work"
source "$(dirname "${BASH_SOURCE[0]}")/../scripts/engine_env.sh"
runs=$(fedem_engine_levels)
supported() { grep -qxF "$1" <<< "$runs"; }
run() { fedem_with_engine "$lib" "$@"; }
bed=$work/levels_bed.xyzr
"$bench" --particles 3000 --steps 1 --threads 1 --write-bed "$bed" > /dev/null 2>&1
bad=0 ran=()
for level in x86-64 x86-64-v3 x86-64-v4; do
  if ! supported "$level"; then
    echo "SKIPPED $level: this CPU cannot run it"
    continue
  fi
  out=$(run "$level" "$bench" --bed "$bed" --steps 400 --threads 2 --write-final "$work/final_$level.xyzr" 2>&1)
  engine=$(awk '/^engine:/{print $2}' <<< "$out")
  if [[ $engine != "$level" ]]; then echo "FAIL: asked for $level, the loader gave '$engine'"; bad=1; continue; fi
  if ! run "$level" "$test_core" --gtest_filter='PairBatch*:HalfKicks*:DemEngine*' > "$work/gtest_$level.log" 2>&1; then
    echo "FAIL: $level: the kernels' unit tests ($work/gtest_$level.log)"; bad=1; continue
  fi
  ran+=("$level")
  [[ $level == x86-64 ]] && continue
  # The largest distance between a sphere's end positions in this build and in the scalar one, against
  # the spheres' smallest radius.
  read -r dmax rmin < <(paste "$work/final_x86-64.xyzr" "$work/final_$level.xyzr" | awk '!/^#/ {
      d = sqrt(($1 - $5) ^ 2 + ($2 - $6) ^ 2 + ($3 - $7) ^ 2); if (d > m) m = d
      if (rmin == "" || $4 < rmin) rmin = $4 } END { printf "%.3g %.3g\n", m, rmin }')
  if awk -v d="$dmax" -v r="$rmin" 'BEGIN { exit !(d <= 1e-6 * r) }'; then
    echo "OK: $level ends within $dmax m of the scalar build after 400 steps (smallest radius $rmin m)"
  else
    echo "FAIL: $level ends $dmax m from the scalar build (limit 1e-6 of the smallest radius, $rmin m)"; bad=1
  fi
done
echo "engine builds run and checked: ${ran[*]}"
exit $bad
