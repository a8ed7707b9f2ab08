#!/usr/bin/env bash
# bevameter end to end on the sand-pass test bed (500 spheres, 40 mm deep): two plates and two
# annular shear-ring tests run, their curves and the fitted Wong-Reece section are written, the plate pressure rises
# with sinkage; bad input exits 1 with the option named.
set -euo pipefail
bin=$1 config=$2 bed=$3
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
set +e
tests=(--at 0.15,0 --region-half 0.2
  --plates 0.03,0.05 --plate-length 0.08 --plate-speed 0.05 --max-sinkage 0.01 --max-pressure 2e4 --min-sinkage 0.002
  --pressures 2e3,6e3 --ring annular --ring-radii 0.012,0.035 --grousers 6 --ring-depth 0.012 --settle 0.05 --shear-distance 0.015 --shear-speed 0.1)
out=$(OMP_NUM_THREADS=1 "$bin" --config "$config" --bed "$bed" --out "$dir" "${tests[@]}" 2>&1)
code=$?
set -e
echo "$out" | grep -v "^bevameter: \(plate\|shear\) " || true
# Without --bed, the scene's relative bed_file is looked for under the data directory.
set +e
missing=$(FEDEM_DATA_DIR=$dir/data "$bin" --config "$config" --out "$dir/missing" "${tests[@]}" 2>&1)
missing_code=$?
set -e
[[ $missing_code == 1 && $missing == *"'$dir/data/pass_bin.fedembed' cannot be read"* ]] ||
  { echo "FAIL: the scene's bed_file is not looked for under the data directory: exit $missing_code, $missing"; exit 1; }
# A fit that is not a valid soil exits 1 after writing the curves; either way the curves are there.
[[ $code == 0 || ( $code == 1 && $out == *"not a valid soil"* ) ]] || { echo "FAIL: exit $code"; exit 1; }
[[ -s $dir/plate_sinkage.csv && -s $dir/shear.csv && -s $dir/wong_reece_fit.yaml ]] || { echo "FAIL: outputs"; exit 1; }
for w in 0.03 0.05; do
  # The loaded part of each curve: its last third presses harder than its first.
  awk -F, -v w=$w 'NR > 1 && $1 == w && $2 > 0 { z[++n] = $3 }
    END { t = int(n / 3); if (n < 15) { print "FAIL: plate " w ": " n " points"; exit 1 }
          for (i = 1; i <= t; i++) { a += z[i]; b += z[n + 1 - i] }
          if (b <= 2 * a) { print "FAIL: plate " w ": pressure " a / t " -> " b / t; exit 1 } }' "$dir/plate_sinkage.csv"
done
[[ $(awk -F, 'NR > 1' "$dir/shear.csv" | cut -d, -f1 | sort -u | wc -l) == 2 ]] || { echo "FAIL: shear tests"; exit 1; }
grep -q "soil: custom" "$dir/wong_reece_fit.yaml" || { echo "FAIL: no fitted section"; exit 1; }
# --refit fits the written curves again to the same numbers, and names a corrupt line.
set +e
again=$("$bin" --config "$config" --refit "$dir" --min-sinkage 0.002 --out "$dir/refit" 2>&1)
set -e
[[ $(echo "$out" | grep "Janosi-Hanamoto") == $(echo "$again" | grep "Janosi-Hanamoto") && -n $(echo "$again" | grep "Janosi-Hanamoto") ]] ||
  { echo "FAIL: refit: $again"; exit 1; }
mkdir -p "$dir/bad" && cp "$dir/plate_sinkage.csv" "$dir/bad/" && { head -3 "$dir/shear.csv"; echo "6000,0.01,x,6000"; } > "$dir/bad/shear.csv"
set +e
err=$("$bin" --config "$config" --refit "$dir/bad" 2>&1); code=$?
set -e
[[ $code == 1 && $err == *"shear.csv line 4: 'x' is not a number"* ]] || { echo "FAIL: corrupt refit: $code $err"; exit 1; }
set +e
err=$("$bin" --config "$config" --bed "$bed" --plates 0.05,0.05 --out "$dir/one" 2>&1); code=$?
set -e
[[ $code == 1 && $err == *"two widths"* ]] || { echo "FAIL: one plate: $code $err"; exit 1; }
set +e
err=$("$bin" --config "$config" --pressures 5e3,-1 2>&1); code=$?
set -e
[[ $code == 1 && $err == *"--pressures"* ]] || { echo "FAIL: negative pressure: $code $err"; exit 1; }
set +e
err=$("$bin" --config "$config" --ring round 2>&1); code=$?
set -e
[[ $code == 1 && $err == *"--ring: 'round' is not a shear ring"* ]] || { echo "FAIL: ring name: $code $err"; exit 1; }
set +e
err=$("$bin" --config "$config" --ring-radii 0.05,0.02 2>&1); code=$?
set -e
[[ $code == 1 && $err == *"outer_radius_m"* ]] || { echo "FAIL: ring radii: $code $err"; exit 1; }
set +e
err=$("$bin" --config "$config" --bed "$bed" --at 0.15,0 --ring-radii 0.03,0.07 2>&1); code=$?
set -e
[[ $code == 1 && $err == *"annular shear ring at (0.150, 0.000) spans"*"beyond the bin's"* ]] ||
  { echo "FAIL: ring beyond the bin: $code $err"; exit 1; }
echo "OK: the bevameter measures plates and shear on a bed, fits them, and refuses bad input"
