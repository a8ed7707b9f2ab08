#!/usr/bin/env bash
# rover_coupling end to end: the shipped rover on hard ground settles, carrying its weight, at a
# coupling period of 10 terrain steps (below the stability estimate) and does not at 80 steps (past
# the measured limit); a scene that cannot be read and a wheel that is not a link are bad input.
set -uo pipefail
exe=$1 src=$2
fail=0
out=$("$exe" --config "$src/config/rover_hard_terrain.yaml" --urdf "$src/urdf/rover_4w.urdf" \
      --periods 1e-3,8e-3 --seconds 1.5)
code=$?
echo "$out"
[[ $code == 0 ]] || { echo "FAIL: exit $code"; fail=1; }
grep -q '^0.001,10,[^,]*,settled,' <<<"$out" || { echo "FAIL: not settled at 1 ms"; fail=1; }
grep -q '^0.008,80,[^,]*,\(bouncing\|diverged\),' <<<"$out" || { echo "FAIL: stable at 8 ms"; fail=1; }
est=$(awk -F, 'NR == 2 {print $3}' <<<"$out")
awk -v e="$est" 'BEGIN {exit !(e > 1e-3 && e < 8e-3)}' || { echo "FAIL: estimate $est not between"; fail=1; }
err=$("$exe" --config /no/such.yaml --urdf "$src/urdf/rover_4w.urdf" 2>&1)
[[ $? == 1 && $err == *"/no/such.yaml"* ]] || { echo "FAIL: a missing scene: $err"; fail=1; }
err=$("$exe" --config "$src/config/rover_hard_terrain.yaml" --urdf "$src/urdf/rover_4w.urdf" --wheels wheel_fl,nope 2>&1)
[[ $? == 1 && $err == *"'nope': no such link"* ]] || { echo "FAIL: a wheel that is no link: $err"; fail=1; }
[[ $fail == 0 ]] && echo "OK: settled below the estimate, unstable past the measured limit, bad input refused"
exit $fail
