#!/usr/bin/env python3
"""Which part of the soil bin shapes the wheel's answer: its depth, its width, or its walls' friction.

Runs the small default bin (config/sand_bin_small.yaml: 0.8 x 0.3 m, 0.1 m of sand) and variants of it
that change one thing at a time: the sand 0.19 m deep (the seed's bin's depth), the bin's surfaces as
rough as the sand (bin_contact friction 0.8 instead of the seed's soil-bin 0.3), both. Each variant gets
its own bed (make_bed, reused when it is up to date) and one pass per slip through the node
(sand_sweep.py), and the table puts the sand part's drawbar pull and sinkage side by side. The seed's
full bin (0.19 m deep, 0.48 m wide) is the shipped config/seed_sand_bin.yaml, swept on its own.

  scripts/bin_study.py [--slips 0.3] [--variants shallow,shallow_rough,deep,deep_rough] [--jobs 1]
                       [--threads 1] [--out DIR, default <data dir>/bin_study]

A shallow pass takes 2-4 minutes on one core, a deep one 3-7 (26,000 spheres); the deep bed takes
about 5 minutes to make once. Measures; asserts nothing.
"""
import argparse
import csv
import os
import subprocess
import sys

import yaml
from fedem_terramechanics import paths

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BASE = os.path.join(ROOT, "config", "sand_bin_small.yaml")

# name: (sand depth [m], bin friction, what it changes)
VARIANTS = {
    "shallow": (0.10, None, "the shipped small bin"),
    "shallow_rough": (0.10, 0.8, "bin surfaces as rough as the sand"),
    "deep": (0.19, None, "sand 0.19 m deep (the seed's bin's depth)"),
    "deep_rough": (0.19, 0.8, "both"),
}


def write_variant(name, out_dir):
    depth, friction, _ = VARIANTS[name]
    with open(BASE) as f:
        scene = yaml.safe_load(f)
    dem = scene["terrain"]["dem"]
    dem["bin_lo_m"][2] = -depth
    if depth != 0.10:  # another bed: another file (the bin's friction does not enter the bed's hash)
        dem["bed_file"] = "beds/sand_bin_small_deep%02d.fedembed" % round(
            depth * 100)
    if friction is not None:
        dem.setdefault("bin_contact", {})["friction"] = friction
    path = os.path.join(out_dir, name + ".yaml")
    with open(path, "w") as f:
        f.write("# Written by scripts/bin_study.py from config/sand_bin_small.yaml: %s.\n" % VARIANTS[name][2])
        yaml.safe_dump(scene, f, sort_keys=False)
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--slips", default="0.3")
    ap.add_argument("--variants", default=",".join(VARIANTS))
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--end-x", type=float, default=0.35)
    ap.add_argument("--port", type=int, default=11951)
    ap.add_argument("--out", default=os.path.join(paths.data_dir(), "bin_study"))
    a = ap.parse_args()
    names = [v for v in a.variants.split(",") if v]
    unknown = [v for v in names if v not in VARIANTS]
    if unknown:
        sys.exit("bin_study: unknown variant(s) %s; known: %s" % (", ".join(unknown), ", ".join(VARIANTS)))
    os.makedirs(a.out, exist_ok=True)
    rows = []
    for k, name in enumerate(names):
        config = write_variant(name, a.out)
        env = dict(os.environ, OMP_NUM_THREADS=str(a.threads))
        subprocess.run([paths.executable("make_bed"), "--config", config],
                       check=True, env=env)
        sweep_dir = os.path.join(a.out, name)
        subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "sand_sweep.py"), "--config", config,
                        "--slips", a.slips, "--jobs", str(a.jobs), "--threads", str(a.threads), "--end-x",
                        str(a.end_x), "--out", sweep_dir, "--port", str(a.port + 20 * k)], check=True)
        with open(os.path.join(sweep_dir, "sweep.csv")) as f:
            for r in csv.DictReader(f):
                rows.append((name, r))
    print("\nbin_study: the sand part of each pass (drawbar pull mean and sd, sinkage mean and at the end)")
    print("  %-14s %5s | %9s %7s | %8s %8s | %s" % ("variant", "slip", "DP [N]", "sd [N]", "mean [mm]",
                                                  "end [mm]", "removed"))
    with open(os.path.join(a.out, "bin_study.csv"), "w") as f:
        w = csv.writer(f)
        w.writerow(["variant", "depth_m", "bin_friction", "slip", "drawbar_pull_n", "drawbar_pull_sd_n",
                    "sinkage_mean_m", "sinkage_end_m", "removed_particles", "complete"])
        for name, r in rows:
            depth, friction, _ = VARIANTS[name]
            print("  %-14s %5.2f | %9.1f %7.1f | %8.1f %8.1f | %s%s" % (
                name, float(r["slip_cmd"]), float(r["sand_drawbar_pull_n"]), float(r["sand_drawbar_pull_n_sd"]),
                1e3 * float(r["sand_sinkage_m"]), 1e3 * float(r["sinkage_end_m"]), r["removed_particles"],
                "" if r["complete"] == "1" else "  (did not finish)"))
            w.writerow([name, depth, friction if friction is not None else 0.3, r["slip_cmd"],
                        r["sand_drawbar_pull_n"], r["sand_drawbar_pull_n_sd"], r["sand_sinkage_m"],
                        r["sinkage_end_m"], r["removed_particles"], r["complete"]])
    print("bin_study: table in %s" % os.path.join(a.out, "bin_study.csv"))


if __name__ == "__main__":
    main()
