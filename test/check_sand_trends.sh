#!/usr/bin/env bash
# The seed's trends, asserted on a sweep through the node (scripts/sand_sweep.py, three passes, one
# thread each so that the numbers do not depend on the machine's core count): a half-size wheel
# (r 0.08 m under 250 N) from the hard strip into a bin of about 4,000 spheres of the shipped sand
# (test/fixtures/config/trend_bin.yaml, the bed made here). Checked: on the strip P = load within 1 %;
# on the sand the mean P is the load within 5 %, the drawbar pull is below the strip's at s = 0.3 and
# 0.6 (not at s = 0, where the strip's reads -0.3 P: the compliant rim rolls on a smaller radius than
# the nominal one, so s = 0 brakes there, see docs/model.md, Surfaces), it rises steeply from
# s = 0 to 0.3 and less from 0.3 to 0.6, the wheel sinks deeper at 0.6 than at 0 and 0.3, and at 0.3 and
# 0.6 it sinks further in the second half of its way over the sand than in the first. Not checked: 0
# against 0.3 in sinkage, which this bin does not separate (the same passes started 10 mm earlier or
# later: 5.5-9.7 mm at s = 0, 7.7-8.4 mm at 0.3, 12.5-16.8 mm at 0.6). Each pass's cost profile
# (node.profile_file) is checked too: steps in every stage, adding up, parts within the run's time; and
# the last pass left running is given the cores the others freed.
set -euo pipefail
root=$1 make_bed=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
py=/usr/bin/python3
config=$root/test/fixtures/config/trend_bin.yaml
OMP_NUM_THREADS=2 "$make_bed" --config "$config" --out "$dir/trend_bin.fedembed" | tail -2
"$py" "$root/scripts/sand_sweep.py" --config "$config" --bed "$dir/trend_bin.fedembed" --urdf "$root/test/fixtures/urdf/wheel_medium.urdf" \
  --slips 0.6,0,0.3 --jobs 2 --threads 1 --end-x 0.4 --port 11521 --out "$dir/sweep"
"$py" - "$dir/sweep" "$config" <<'PY'
import csv, os, sys
import yaml
from fedem_terramechanics import sand_runs
d, load = sys.argv[1], float(yaml.safe_load(open(sys.argv[2]))["rig"]["vertical_load_n"])
rows = {round(float(r["slip_cmd"]), 2): {k: float(v) for k, v in r.items()}
        for r in csv.DictReader(open(os.path.join(d, "sweep.csv")))}
assert sorted(rows) == [0.0, 0.3, 0.6], rows.keys()
fails = []
def check(ok, what):
    print("  %s  %s" % ("ok  " if ok else "FAIL", what))
    if not ok:
        fails.append(what)
for s, r in sorted(rows.items()):
    check(r["complete"] == 1, "s = %.1f: the pass reached its end" % s)
    check(abs(r["hard_normal_force_n"] - load) < 0.01 * load, "s = %.1f: strip P %.1f N = load within 1 %%" % (s, r["hard_normal_force_n"]))
    check(abs(r["sand_normal_force_n"] - load) < 0.05 * load, "s = %.1f: sand P %.1f N = load within 5 %%" % (s, r["sand_normal_force_n"]))
    if s > 0:
        check(r["sand_drawbar_pull_n"] < r["hard_drawbar_pull_n"],
              "s = %.1f: drawbar pull on sand %.1f N < on the strip %.1f N" % (s, r["sand_drawbar_pull_n"], r["hard_drawbar_pull_n"]))
dp = {s: r["sand_drawbar_pull_n"] for s, r in rows.items()}
rise_low, rise_high = dp[0.3] - dp[0.0], dp[0.6] - dp[0.3]
check(rise_low > 20.0, "drawbar pull rises from s = 0 to 0.3: %.1f -> %.1f N" % (dp[0.0], dp[0.3]))
check(abs(rise_high) < rise_low, "and changes less from 0.3 to 0.6: %.1f -> %.1f N" % (dp[0.3], dp[0.6]))
sk = {s: 1e3 * r["sand_sinkage_m"] for s, r in rows.items()}
check(sk[0.6] > max(sk[0.0], sk[0.3]), "mean sinkage deepest at s = 0.6: %.1f, %.1f, %.1f mm at 0, 0.3, 0.6" %
      (sk[0.0], sk[0.3], sk[0.6]))
for s in (0.3, 0.6):
    meta, samples = sand_runs.load_pass(os.path.join(d, "pass_s%.2f.csv" % s))
    _, sand = sand_runs.split(samples, 0.0, meta["wheel_radius"])
    mid = 0.5 * (sand[0]["x_m"] + sand[-1]["x_m"])
    first = [r["sinkage_m"] for r in sand if r["x_m"] < mid]
    second = [r["sinkage_m"] for r in sand if r["x_m"] >= mid]
    a, b = 1e3 * sum(first) / len(first), 1e3 * sum(second) / len(second)
    check(b > a, "s = %.1f: sinkage rises with distance: %.1f mm in the first half of the sand, %.1f in the second" % (s, a, b))
from fedem_terramechanics import cost_profile
for s in sorted(rows):
    prof = cost_profile.read(os.path.join(d, "pass_s%.2f.csv.profile.csv" % s))
    stages = [prof[k] for k in cost_profile.STAGES]
    check(all(st["steps"] > 0 for st in stages), "s = %.1f: the profile has steps in every stage: %s" %
          (s, ", ".join("%s %d" % (k, prof[k]["steps"]) for k in cost_profile.STAGES)))
    check(sum(st["steps"] for st in stages) == prof["total"]["steps"] == prof["run"]["steps"],
          "s = %.1f: the stages' steps add up to the run's, %d" % (s, prof["run"]["steps"]))
    parts = sum(prof["total"][k] for k in cost_profile.PARTS)
    check(abs(parts - prof["total"]["wall_s"]) < 1e-3 and 0 < prof["total"]["wall_s"] <= prof["run"]["wall_s"],
          "s = %.1f: the parts add up to the simulation's %.2f s, within the run's %.2f s" %
          (s, prof["total"]["wall_s"], prof["run"]["wall_s"]))
    check(prof["total"]["particle_steps"] > 0, "s = %.1f: %.3g particle-steps" % (s, prof["total"]["particle_steps"]))
check(os.path.exists(os.path.join(d, "cost_profile.csv")), "the sweep's cost_profile.csv")
# The pass left running alone at the end is given the freed cores (node.threads).
if (os.cpu_count() or 1) >= 2:
    given = [s for s in sorted(rows) if "runs on %d threads" % (os.cpu_count() or 1) in open(os.path.join(d, "pass_s%.2f.log" % s)).read()]
    check(len(given) >= 1, "a pass left alone was given every core: %s" % given)
if fails:
    sys.exit("sand trends: %d check(s) failed" % len(fails))
print("sand trends: OK")
PY
