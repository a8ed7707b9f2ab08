#!/usr/bin/env bash
# wong_reece_table's regime grid end to end: on dry sand the seed's wheel carries 500 N with a sinkage
# below its radius at every slip and 5 kN at none (exit 2, "no" rows), the sinkage grows with the load,
# and bad input exits 1 naming the value.
set -euo pipefail
bin=$1
csv=$(mktemp --suffix=.csv)
trap 'rm -f "$csv"' EXIT
set +e
"$bin" --soil dry_sand --load 500,1000,5000 --slips 0,0.3,0.6 --max-fraction 1.0 --csv "$csv" > /dev/null
code=$?
set -e
[[ $code == 2 ]] || { echo "FAIL: exit $code, expected 2 (cells without an answer)"; exit 1; }
rows() { awk -F, -v w="$1" -v a="$2" 'NR > 1 && $2 == w && $10 == a' "$csv" | wc -l; }
[[ $(rows 500 yes) == 3 && $(rows 1000 yes) == 3 && $(rows 5000 no) == 3 ]] ||
  { echo "FAIL: answers"; cat "$csv"; exit 1; }
awk -F, 'NR > 1 && $3 == 0.3 && $10 == "yes" { z[$2] = $5 } END { exit !(z[500] > 0 && z[1000] > z[500] && z[1000] < 1) }' "$csv" ||
  { echo "FAIL: sinkage does not grow with the load"; cat "$csv"; exit 1; }
set +e
err=$("$bin" --load 500,x 2>&1); code=$?
set -e
[[ $code == 1 && $err == *"--load"* ]] || { echo "FAIL: bad load: $code $err"; exit 1; }
echo "OK: wong_reece_table maps where the soil carries the load, and refuses bad input"
