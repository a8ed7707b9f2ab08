#!/usr/bin/env bash
# The speed-accuracy matrix end to end on the sand-pass test bed (500 spheres, 40 mm deep, a 0.05 m
# wheel under 30 N): the finest DEM run, a coarse-grained one (its own bed, made here) and the
# Wong-Reece model, one slip each through the node; the matrix and summary are written with costs and
# errors, coarse graining cuts the particle count by about 1.5^3, the reference's error against itself
# is zero, the chart is drawn; an unknown variant is refused by name, the fitted Wong-Reece variant
# without its fit file too.
set -euo pipefail
root=$1 bed=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
py=/usr/bin/python3
"$py" "$root/scripts/speed_accuracy.py" --config "$root/test/fixtures/config/pass_bin.yaml" --bed "$bed" \
  --urdf "$root/test/fixtures/urdf/wheel_small.urdf" --variants dem_full,dem_region_cg1.5,wong_reece_lete \
  --slips 0.3 --end-x 0.12 --jobs 2 --out "$dir"
for f in matrix.csv summary.csv beds/dem_region_cg1.5.fedembed; do
  [[ -s $dir/$f ]] || { echo "FAIL: $f missing"; exit 1; }
done
"$py" - "$dir" <<'PY'
import csv, math, os, sys
d = sys.argv[1]
rows = {r["variant"]: r for r in csv.DictReader(open(os.path.join(d, "summary.csv")))}
assert set(rows) == {"dem_full", "dem_region_cg1.5", "wong_reece_lete"}, rows.keys()
for name, r in rows.items():
    assert r["passes"] == "1" and r["complete"] == "1", (name, r)
    assert float(r["cost_wall_per_sim_s"]) > 0, (name, r)
full, cg, wr = rows["dem_full"], rows["dem_region_cg1.5"], rows["wong_reece_lete"]
assert float(full["dp_rms_error_vs_dem_full_n"]) == 0 and float(full["sinkage_rms_error_vs_dem_full_m"]) == 0, full
ratio = int(full["particles"]) / max(1, int(cg["particles"]))
assert 2.0 < ratio < 5.5, "coarse graining x1.5 kept %s of %s particles" % (cg["particles"], full["particles"])
assert int(wr["particles"]) == 0, wr
for key in ("dp_rms_error_vs_dem_full_n", "sinkage_rms_error_vs_dem_full_m"):
    assert math.isfinite(float(cg[key])) and math.isfinite(float(wr[key])), (key, cg, wr)
assert float(wr["dp_rms_error_vs_wong_reece_lete_n"]) == 0, wr
print("speed_accuracy: %d -> %d particles with coarse graining x1.5 (%.1fx)" % (int(full["particles"]), int(cg["particles"]), ratio))
PY
"$py" "$root/scripts/plot_speed_accuracy.py" "$dir"
[[ -s $dir/speed_accuracy.png ]] || { echo "FAIL: no chart"; exit 1; }
set +e
err=$("$py" "$root/scripts/speed_accuracy.py" --variants dem_fast --out "$dir/x" 2>&1); code=$?
set -e
[[ $code != 0 && $err == *"unknown variant(s) dem_fast"* ]] || { echo "FAIL: unknown variant: $code $err"; exit 1; }
set +e
err=$("$py" "$root/scripts/speed_accuracy.py" --config "$root/test/fixtures/config/pass_bin.yaml" --bed "$bed" \
  --variants wong_reece_fitted --out "$dir/y" 2>&1); code=$?
set -e
[[ $code != 0 && $err == *"wong_reece_fitted needs --wong-reece-fit"* ]] || { echo "FAIL: fit file: $code $err"; exit 1; }
echo "speed_accuracy end to end: OK"
