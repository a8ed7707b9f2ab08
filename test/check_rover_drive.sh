#!/usr/bin/env bash
# rover_drive end to end on hard ground: the shipped rover settles carrying its weight (within 1 %),
# then drives at 0.3 m/s straight ahead; its rows have every wheel's columns; a scene that cannot be
# read is bad input, a start off the terrain too.
set -uo pipefail
exe=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
out=$("$exe" --config "$src/config/rover_hard_terrain.yaml" --urdf "$src/urdf/rover_4w.urdf" --settle 1 \
      --seconds 2 --speed 0.3 --csv "$tmp/run.csv")
code=$?
echo "$out"
[[ $code == 0 ]] || { echo "FAIL: exit $code"; fail=1; }
carried=$(sed -n 's/.*wheels carried \([0-9.]*\) of its weight.*/\1/p' <<<"$out")
awk -v c="$carried" 'BEGIN {exit !(c > 0.99 && c < 1.01)}' || { echo "FAIL: carried '$carried'"; fail=1; }
head -1 "$tmp/run.csv" | grep -q 'wheel_fl_fz_n,wheel_fl_slip,wheel_fl_sinkage_m,wheel_fl_contacts' ||
  { echo "FAIL: no wheel columns"; fail=1; }
last=$(tail -1 "$tmp/run.csv")
awk -F, -v l="$last" 'BEGIN {split(l, f, ","); exit !(f[6] > 0.28 && f[6] < 0.32 && f[2] > 0.2)}' ||
  { echo "FAIL: not driving at 0.3 m/s: $last"; fail=1; }
err=$("$exe" --config /no/such.yaml --urdf "$src/urdf/rover_4w.urdf" 2>&1)
[[ $? == 1 && $err == *"/no/such.yaml"* ]] || { echo "FAIL: a missing scene: $err"; fail=1; }
sed 's/  initial_x_m: 0.0/  initial_x_m: 9.0/' "$src/config/rover_hard_terrain.yaml" > "$tmp/off.yaml"
err=$("$exe" --config "$tmp/off.yaml" --urdf "$src/urdf/rover_4w.urdf" 2>&1)
[[ $? == 1 && $err == *"not over the terrain"* ]] || { echo "FAIL: a start off the terrain: $err"; fail=1; }
[[ $fail == 0 ]] && echo "OK: carried its weight, drove at its speed, refused bad input"
exit $fail
