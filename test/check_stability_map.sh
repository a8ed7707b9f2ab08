#!/usr/bin/env bash
# stability_map end to end on three cells of the seed's sand (R = 5 mm, E = 75 GPa): a step well inside
# the limits is stable and resolves the collision (restitution 0.5), the seed's own step (1e-5 s, about
# twice the Rayleigh time) runs but resolves the collision so badly that the restitution is far off, and
# a step past the Hertz time trips a guard that names itself and restores the last good state. Bad input
# exits 1.
set -euo pipefail
bin=$1
csv=$(mktemp --suffix=.csv)
trap 'rm -f "$csv"' EXIT
OMP_NUM_THREADS=1 "$bin" --youngs 7.5e10 --dt 1e-6,1e-5,1e-4 --csv "$csv"
cell() { awk -F, -v dt="$1" -v col="$2" 'NR > 1 && $3 + 0 == dt + 0 { print $col }' "$csv"; }
[[ $(cell 1e-6 7) == stable ]] || { echo "FAIL: dt 1e-6 is not stable: $(cell 1e-6 7)"; exit 1; }
awk -v e="$(cell 1e-6 11)" 'BEGIN { exit !(e > 0.48 && e < 0.52) }' || { echo "FAIL: e at 1e-6: $(cell 1e-6 11)"; exit 1; }
awk -v e="$(cell 1e-5 11)" 'BEGIN { exit !(e > 0.6) }' || { echo "FAIL: e at the seed's step: $(cell 1e-5 11)"; exit 1; }
out=$(cell 1e-4 7)
[[ $out == energy || $out == speed || $out == overlap || $out == nonfinite ]] || { echo "FAIL: dt 1e-4: $out"; exit 1; }
grep -q "restored the last good state" "$csv" || { echo "FAIL: no restored state in the message"; exit 1; }
set +e
err=$("$bin" --dt 1e-6,abc 2>&1); code=$?
set -e
[[ $code == 1 && $err == *"'abc' is not a positive number"* ]] || { echo "FAIL: bad list: $code $err"; exit 1; }
echo "OK: stability_map finds the stable step, the seed's badly resolved one and the unstable one, and refuses bad input"
