#!/usr/bin/env bash
# angle_of_repose end to end on a small column: it reports an angle, rolling resistance steepens the
# heap, and bad input exits 1.
set -euo pipefail
bin=$1
run() { OMP_NUM_THREADS=1 "$bin" --column 0.06 0.12 --depth 0.04 --max-time 2.0 "$@" 2>/dev/null | sed -E 's/^angle of repose ([0-9.]+) deg.*/\1/'; }
a0=$(run --rolling-friction 0.05)
a5=$(run --rolling-friction 0.5)
echo "angle of repose: ${a0} deg with rolling friction 0.05, ${a5} deg with 0.5"
awk -v a="$a0" -v b="$a5" 'BEGIN { exit !(a > 3 && b < 60 && b > a + 5) }' || { echo "FAIL: angles $a0 $a5"; exit 1; }
set +e
err=$("$bin" --column -1 0.1 2>&1); code=$?
set -e
[[ $code == 1 && $err == *"must be positive"* ]] || { echo "FAIL: bad column: $code $err"; exit 1; }
echo "OK: angle_of_repose measures a heap that rolling resistance steepens, and refuses bad input"
