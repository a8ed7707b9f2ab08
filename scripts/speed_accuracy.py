#!/usr/bin/env python3
"""The speed-accuracy matrix: each terrain model and DEM reduction on the same wheel, load and slips.

  speed_accuracy.py [--config SCENE.yaml] [--slips 0.1,...,0.6] [--variants a,b,...] [--jobs J]
                    [--out DIR] [--reuse] [--end-x X] [--bed BED] [--urdf URDF]

Every variant is the base scene (default config/sand_bin_small.yaml) with a few values changed
(VARIANTS below); each runs the slips through the node exactly as the main job does
(scripts/sand_sweep.py: one roslaunch per slip, J at a time). A variant whose sand differs from the
base's gets its own bed (make_bed, cached in DIR/beds). Measured per pass: its cost (wall seconds per
simulated second on this machine, and the particle count) and its answer (drawbar pull and sinkage,
means over the sand part). Errors are RMS over the slips against each reference variant (the finest
DEM run, and the Wong-Reece model). Writes DIR/matrix.csv (a row per variant and slip),
DIR/summary.csv (a row per variant; with the RMS over the slips of each pass's standard error of its
mean drawbar pull, the noise floor an error must clear to mean anything) and prints the table; scripts/plot_speed_accuracy.py charts it.
--bed replaces the base scene's bed file, --urdf the wheel (as in sand_sweep.py). The variant
wong_reece_fitted (not in the default list) needs --wong-reece-fit, a bevameter fit of the same sand.
--reuse keeps a variant's earlier sweep when its DIR/<variant>/sweep.csv exists (to resume).
Measures only: nothing here asserts a time. Exit 1 when a variant failed (its passes are still used).
Needs the ROS environment (scripts/setup.sh).
"""
import argparse
import copy
import csv
import glob
import math
import os
import re
import subprocess
import sys

import yaml
from fedem_terramechanics import paths

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, ".."))


def dem(scene):
    return scene["terrain"]["dem"]


def set_step(scene, dt):
    """The DEM step and the rig's step (a whole number of DEM steps: the same)."""
    dem(scene)["time_step_s"] = dt
    scene.setdefault("integrator", {})["time_step_s"] = dt


def coarse(f):
    def apply(scene):
        dem(scene)["coarse_grain"] = f
        set_step(scene, dem(scene)["time_step_s"] * f)  # the limits grow with the radius (spin_mode.h)
    return apply


def softer(youngs, dt):
    def apply(scene):
        dem(scene)["sand"]["material"]["youngs_modulus_pa"] = youngs
        # Overlaps grow as E^(-2/3): the guard that stops a diverging run is raised with them.
        g = dem(scene).setdefault("guards", {})
        g["max_overlap_fraction"] = min(0.6, g.get("max_overlap_fraction", 0.35) * (1e8 / youngs) ** (2.0 / 3.0))
        set_step(scene, dt)
    return apply


def no_region(scene):
    dem(scene).setdefault("active_region", {})["enabled"] = False


def no_sleep(scene):
    dem(scene).setdefault("sleep", {})["enabled"] = False


def region(scene):
    dem(scene).setdefault("active_region", {})["enabled"] = True


def sleep(scene):
    dem(scene)["sleep"] = {"enabled": True, "speed_m_s": 0.002, "wake_speed_m_s": 0.02, "rest_steps": 2000,
                           "wake_distance_m": 0.05}


def wong_reece(soil):
    def apply(scene):
        d = dem(scene)
        lo, hi = d["bin_lo_m"], d["bin_hi_m"]
        scene["terrain"]["model"] = "wong_reece"
        scene["terrain"]["wong_reece"] = {"soil": soil, "x_start_m": lo[0], "length_m": hi[0] - lo[0],
                                          "width_m": hi[1] - lo[1]}
    return apply


FIT = {}  # the terrain.wong_reece section of a bevameter fit (--wong-reece-fit), for wong_reece_fitted


def wong_reece_fitted(scene):
    if not FIT:
        raise SystemExit("speed_accuracy: wong_reece_fitted needs --wong-reece-fit FILE (tools/bevameter's "
                         "wong_reece_fit.yaml, or a section like it)")
    wong_reece("custom")(scene)
    scene["terrain"]["wong_reece"]["custom"] = dict(FIT["custom"])


# name: (what it is, changes to the base scene, whether its sand needs its own bed)
VARIANTS = {
    "dem_full": ("DEM, every sphere moves (the finest run: the reference)", [no_region, no_sleep], False),
    "dem_region": ("DEM, active region, no sleeping", [region, no_sleep], False),
    "dem_region_sleep": ("DEM, active region, sleeping (below 2 mm/s for 2000 steps, woken at 2 cm/s, 5 cm from the "
                         "wheel: the shipped default)", [region, sleep], False),
    "dem_region_cg1.5": ("DEM, the shipped reductions, coarse-grained x1.5", [region, coarse(1.5)], True),
    "dem_region_cg2": ("DEM, the shipped reductions, coarse-grained x2", [region, coarse(2.0)], True),
    "dem_region_E5e7": ("DEM, the shipped reductions, E = 50 MPa (half), dt 2.2e-5 s", [region, softer(5e7, 2.2e-5)], True),
    "wong_reece_lete": ("Wong-Reece, LETE sand preset (uncalibrated)", [wong_reece("lete_sand")], False),
    "wong_reece_fitted": ("Wong-Reece, soil fitted by the virtual bevameter on this sand (--wong-reece-fit)",
                          [wong_reece_fitted], False),
}
DEFAULT_VARIANTS = [v for v in VARIANTS if v != "wong_reece_fitted"]  # that one needs a fit file
REFERENCES = ("dem_full", "wong_reece_lete")


def derive(base, name, out):
    scene = copy.deepcopy(base)
    _, changes, own_bed = VARIANTS[name]
    for c in changes:
        c(scene)
    if own_bed:
        dem(scene)["bed_file"] = os.path.join(out, "beds", name + ".fedembed")
    path = os.path.join(out, name, "scene.yaml")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write("# %s: %s (written by speed_accuracy.py from the base scene)\n" % (name, VARIANTS[name][0]))
        yaml.safe_dump(scene, f, sort_keys=False)
    return scene, path


def particles_in(directory):
    """The particle count the node logged when it loaded the terrain."""
    for log in sorted(glob.glob(os.path.join(directory, "pass_*.log"))):
        m = re.search(r"terrain '\w+' \((\d+) particles\)", open(log, errors="replace").read())
        if m:
            return int(m.group(1))
    return 0


def read_sweep(directory):
    path = os.path.join(directory, "sweep.csv")
    if not os.path.exists(path):
        return {}
    return {round(float(r["slip_cmd"]), 6): r for r in csv.DictReader(open(path))}


def rms(values):
    values = [v for v in values if not math.isnan(v)]
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else math.nan


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--config", default=os.path.join(ROOT, "config", "sand_bin_small.yaml"))
    ap.add_argument("--slips", default="0.1,0.2,0.3,0.4,0.5,0.6")
    ap.add_argument("--variants", default=",".join(DEFAULT_VARIANTS))
    ap.add_argument("--wong-reece-fit", default="", help="a bevameter fit (YAML with terrain.wong_reece.custom) "
                    "for the wong_reece_fitted variant")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--end-x", type=float, default=0.35)
    ap.add_argument("--out", default=os.path.join(paths.data_dir(), "speed_accuracy"))
    ap.add_argument("--reuse", action="store_true")
    ap.add_argument("--bed", default="", help="the base scene's bed file (default: the scene's)")
    ap.add_argument("--urdf", default="", help="the wheel's URDF (default: sand_sweep.py's)")
    args = ap.parse_args()
    out = os.path.abspath(args.out)
    names = [v for v in args.variants.split(",") if v]
    unknown = [v for v in names if v not in VARIANTS]
    if unknown:
        raise SystemExit("speed_accuracy: unknown variant(s) %s (known: %s)" % (", ".join(unknown), ", ".join(VARIANTS)))
    try:
        slips = [float(s) for s in args.slips.split(",") if s.strip()]
    except ValueError:
        raise SystemExit("speed_accuracy: --slips %r is not a comma-separated list of numbers" % args.slips)
    with open(args.config) as f:
        base = yaml.safe_load(f)
    if args.wong_reece_fit:
        with open(args.wong_reece_fit) as f:
            fit = yaml.safe_load(f)
        try:
            FIT.update(fit["terrain"]["wong_reece"])
            FIT["custom"]["n"]
        except (KeyError, TypeError):
            raise SystemExit("speed_accuracy: %s has no terrain.wong_reece.custom section" % args.wong_reece_fit)
    if base.get("terrain", {}).get("model") != "dem":
        raise SystemExit("speed_accuracy: the base scene %s must be a 'dem' sand bin" % args.config)
    if args.bed:
        dem(base)["bed_file"] = os.path.abspath(args.bed)
    make_bed = paths.executable("make_bed")
    failed = []
    for name in names:
        scene, path = derive(base, name, out)
        directory = os.path.dirname(path)
        if args.reuse and os.path.exists(os.path.join(directory, "sweep.csv")):
            print("speed_accuracy: %s: reusing %s" % (name, directory), flush=True)
            continue
        print("speed_accuracy: %s: %s" % (name, VARIANTS[name][0]), flush=True)
        if scene["terrain"]["model"] == "dem":
            os.makedirs(os.path.join(out, "beds"), exist_ok=True)
            if subprocess.call([make_bed, "--config", path]) != 0:
                print("speed_accuracy: %s: make_bed failed" % name, file=sys.stderr)
                failed.append(name)
                continue
        rc = subprocess.call([sys.executable, os.path.join(HERE, "sand_sweep.py"), "--config", path,
                              "--slips", args.slips, "--jobs", str(args.jobs), "--end-x", repr(args.end_x),
                              "--out", directory] + (["--urdf", os.path.abspath(args.urdf)] if args.urdf else []))
        if rc != 0:
            failed.append(name)

    # The matrix: a row per variant and slip, errors against each reference at the same slip.
    sweeps = {n: read_sweep(os.path.join(out, n)) for n in VARIANTS}
    references = [r for r in REFERENCES + ("wong_reece_fitted",) if sweeps[r] or r in REFERENCES]
    rows = []
    for name in names:
        count = particles_in(os.path.join(out, name))
        for s in slips:
            r = sweeps[name].get(round(s, 6))
            if r is None:
                continue
            wall, sim = float(r.get("wall_s", "nan")), float(r.get("simulated_s", "nan"))
            row = {"variant": name, "slip": s, "particles": count, "complete": int(r["complete"]),
                   "wall_s": wall, "simulated_s": sim, "cost_wall_per_sim_s": wall / sim if sim > 0 else math.nan,
                   "drawbar_pull_n": float(r["sand_drawbar_pull_n"]), "sinkage_m": float(r["sand_sinkage_m"])}
            # The pass's own scatter: the standard error of its sand-part mean drawbar pull if the
            # samples were independent (a lower bound: neighbouring samples are correlated).
            samples = max(1, int(r["samples_sand"]))
            row["dp_standard_error_n"] = float(r["sand_drawbar_pull_n_sd"]) / math.sqrt(samples)
            for ref in references:
                q = sweeps[ref].get(round(s, 6))
                row["dp_error_vs_%s_n" % ref] = (row["drawbar_pull_n"] - float(q["sand_drawbar_pull_n"])) if q else math.nan
                row["sinkage_error_vs_%s_m" % ref] = (row["sinkage_m"] - float(q["sand_sinkage_m"])) if q else math.nan
            rows.append(row)
    if not rows:
        raise SystemExit("speed_accuracy: no variant produced a pass")
    columns = list(rows[0].keys())
    with open(os.path.join(out, "matrix.csv"), "w") as f:
        f.write(",".join(columns) + "\n")
        for r in rows:
            f.write(",".join(repr(r[c]) if isinstance(r[c], float) else str(r[c]) for c in columns) + "\n")

    summary = []
    for name in names:
        mine = [r for r in rows if r["variant"] == name]
        if not mine:
            continue
        s = {"variant": name, "description": VARIANTS[name][0], "passes": len(mine),
             "complete": sum(r["complete"] for r in mine), "particles": mine[0]["particles"],
             "cost_wall_per_sim_s": sum(r["wall_s"] for r in mine) / sum(r["simulated_s"] for r in mine)}
        s["dp_rms_standard_error_n"] = rms([r["dp_standard_error_n"] for r in mine])
        for ref in references:
            s["dp_rms_error_vs_%s_n" % ref] = rms([r["dp_error_vs_%s_n" % ref] for r in mine])
            s["sinkage_rms_error_vs_%s_m" % ref] = rms([r["sinkage_error_vs_%s_m" % ref] for r in mine])
        summary.append(s)
    columns = list(summary[0].keys())
    with open(os.path.join(out, "summary.csv"), "w") as f:
        f.write(",".join(columns) + "\n")
        for s in summary:
            f.write(",".join('"%s"' % s[c] if c == "description" else str(s[c]) for c in columns) + "\n")
    print("Speed and accuracy (slips %s; errors RMS over the slips, sand part: drawbar pull [N] / sinkage [mm]):"
          % args.slips)
    print("  %-18s %9s %14s %12s" % ("variant", "particles", "wall s / sim s", "DP s.e. [N]") +
          "".join(" | vs %-17s" % ref for ref in references))
    for s in summary:
        line = "  %-18s %9d %14.1f %12.1f" % (s["variant"], s["particles"], s["cost_wall_per_sim_s"],
                                             s["dp_rms_standard_error_n"])
        for ref in references:
            line += " | %8.1f N %6.2f mm" % (s["dp_rms_error_vs_%s_n" % ref], 1e3 * s["sinkage_rms_error_vs_%s_m" % ref])
        if s["complete"] != s["passes"]:
            line += "  (%d of %d passes complete)" % (s["complete"], s["passes"])
        print(line)
    print("speed_accuracy: wrote %s and %s" % (os.path.join(out, "matrix.csv"), os.path.join(out, "summary.csv")))
    if failed:
        print("speed_accuracy: failed: %s" % ", ".join(failed), file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
