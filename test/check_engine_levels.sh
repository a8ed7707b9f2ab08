#!/usr/bin/env bash
# Every build of the engine this CPU runs (the core library's x86-64 levels, CMakeLists.txt): the
# loader's own choice is the expected one, FEDEM_ENGINE gives the build it names, its vector kernels
# pass their unit tests, and a bed stepped with it ends where the scalar build's does, to within
# rounding (the builds contract a*b+c into fused multiply-adds differently, so they agree to
# rounding, not bit for bit). A level the CPU cannot run is refused with a message; a name that is no
# level too.
# Usage: check_engine_levels.sh DEM_BENCHMARK TEST_CORE WORK_DIR
set -euo pipefail
bench=$1 test_core=$2 work=$3
mkdir -p "$work"
source "$(dirname "${BASH_SOURCE[0]}")/../scripts/engine_env.sh"
runs=$(fedem_engine_levels)
supported() { grep -qxF "$1" <<< "$runs"; }
engineOf() { awk '/^engine:/{print $2}' <<< "$1"; }
bed=$work/levels_bed.xyzr
"$bench" --particles 3000 --steps 1 --threads 1 --write-bed "$bed" > /dev/null 2>&1
bad=0 ran=()
expected=x86-64
supported x86-64-v3 && expected=x86-64-v3
for asked in "" auto; do
  engine=$(engineOf "$(FEDEM_ENGINE=$asked "$bench" --bed "$bed" --steps 1 --threads 1 2>&1)")
  if [[ $engine == "$expected" ]]; then echo "OK: FEDEM_ENGINE='$asked': the loader's choice, $engine"
  else echo "FAIL: FEDEM_ENGINE='$asked' gave '$engine', not the loader's choice $expected"; bad=1; fi
done
# Refusals: exit code 1 and a message naming the variable, before the program does anything.
refused() {
  local out rc=0
  out=$(FEDEM_ENGINE=$1 "$bench" --bed "$bed" --steps 1 --threads 1 2>&1) || rc=$?
  if [[ $rc == 1 && $out == *"FEDEM_ENGINE=$1: $2"* && $out != *"engine:"* ]]; then echo "OK: FEDEM_ENGINE=$1 refused: $out"
  else echo "FAIL: FEDEM_ENGINE=$1: exit $rc, '$out' (expected exit 1 and '$2')"; bad=1; fi
}
refused x86-64-v5 "not an engine build"
for level in x86-64 x86-64-v3 x86-64-v4; do
  if ! supported "$level"; then
    echo "SKIPPED $level: this CPU cannot run it"
    refused "$level" "this CPU cannot run it"
    continue
  fi
  out=$(FEDEM_ENGINE=$level "$bench" --bed "$bed" --steps 400 --threads 2 --write-final "$work/final_$level.xyzr" 2>&1)
  engine=$(engineOf "$out")
  if [[ $engine != "$level" ]]; then echo "FAIL: asked for $level, ran '$engine'"; bad=1; continue; fi
  if ! FEDEM_ENGINE=$level "$test_core" --gtest_filter='PairBatch*:HalfKicks*:DemEngine*' > "$work/gtest_$level.log" 2>&1; then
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
