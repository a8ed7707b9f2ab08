#!/usr/bin/env bash
# make_bed end to end on a tiny bin: generates, consolidates to steady state, writes the bed and the
# energy history; a second run with the same parameters reuses the cached bed; bad input exits 1.
set -euo pipefail
bin=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
out=$("$bin" --box 0.12 0.1 0.06 --cache "$dir/beds" --energy-csv "$dir/energy.csv" 2>/dev/null)
echo "$out"
grep -q "steady after" <<<"$out" || { echo "FAIL: not steady"; exit 1; }
[[ $(ls "$dir"/beds/bed_*.fedembed | wc -l) == 1 ]] || { echo "FAIL: no cached bed"; exit 1; }
[[ $(wc -l < "$dir/energy.csv") -gt 10 ]] || { echo "FAIL: no energy history"; exit 1; }
again=$("$bin" --box 0.12 0.1 0.06 --cache "$dir/beds" 2>/dev/null)
grep -q "reusing" <<<"$again" || { echo "FAIL: cached bed not reused: $again"; exit 1; }
set +e
err=$("$bin" --box 0.12 0.1 0.06 --method sideways --out "$dir/x.fedembed" 2>&1); code=$?
set -e
[[ $code == 1 && $err == *"unknown method 'sideways'"* ]] || { echo "FAIL: bad method: $code $err"; exit 1; }
echo "OK: make_bed generates, consolidates, caches and refuses bad input"
