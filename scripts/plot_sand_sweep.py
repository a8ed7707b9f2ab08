#!/usr/bin/env python3
"""Charts of a sand sweep (scripts/sand_sweep.py), headless, as PNG in the sweep's folder:

  time_series.png      vertical reaction P, drawbar pull N and sinkage against time for every pass, the
                       hard-to-sand transition (the wheel centre over the bin's front edge) marked
                       (the seed's Figs. 13-15)
  drawbar_vs_slip.png  mean drawbar pull on the sand and on the hard strip against slip, with the spread
                       (the seed's Fig. 16)
  sinkage_vs_distance.png  sinkage against the distance travelled on the sand, one line per slip
                       (the seed's Fig. 17)
  bed_top_view.png     the bed after the pass nearest --figure-slip, seen from above, each sphere coloured
                       by its vertical displacement over the pass (the seed's Fig. 11)
  bed_side_section.png particle velocity vectors in the mid-plane slice under the wheel at the end of that
                       pass (the seed's Fig. 12)
  (these two need the pass's cloud files, written by the pass controller)

  plot_sand_sweep.py SWEEP_DIR --bin-x X
"""
import argparse
import csv
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from fedem_terramechanics import sand_runs  # noqa: E402


def pass_csvs(directory):
    """The passes' CSVs in a sweep folder (not the region check's passes, not the cloud files or the
    cost profiles beside them)."""
    return [p for p in sorted(glob.glob(os.path.join(directory, "pass_s*.csv")))
            if "_region_x" not in p and ".cloud_" not in p and not p.endswith(".profile.csv")]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dir")
    ap.add_argument("--bin-x", type=float, default=0.0, help="x of the bin's front edge [m]")
    ap.add_argument("--figure-slip", type=float, default=0.3, help="the pass shown in the bed figures")
    args = ap.parse_args()
    passes = []
    for path in pass_csvs(args.dir):
        try:
            passes.append(sand_runs.load_pass(path))
        except (OSError, ValueError) as e:
            print("plot_sand_sweep: skipping %s: %s" % (path, e), file=sys.stderr)
    if not passes:
        raise SystemExit("plot_sand_sweep: no pass CSVs in %s" % args.dir)
    cmap = plt.get_cmap("viridis")
    colour = lambda k: cmap(k / max(1, len(passes) - 1))  # noqa: E731

    fig, axes = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    for k, (meta, rows) in enumerate(passes):
        t = [r["time_s"] for r in rows]
        label = "s = %.1f" % meta["slip_cmd"]
        axes[0].plot(t, [r["normal_force_n"] for r in rows], color=colour(k), lw=0.8, label=label)
        axes[1].plot(t, [r["drawbar_pull_n"] for r in rows], color=colour(k), lw=0.8)
        axes[2].plot(t, [1e3 * r["sinkage_m"] for r in rows], color=colour(k), lw=0.8)
        cross = next((r["time_s"] for r in rows if r["x_m"] >= args.bin_x), None)
        if cross is not None:
            for ax in axes:
                ax.axvline(cross, color=colour(k), ls=":", lw=0.8)
    axes[0].set_ylabel("vertical reaction P [N]")
    axes[1].set_ylabel("drawbar pull N [N]")
    axes[2].set_ylabel("sinkage [mm]")
    axes[2].set_xlabel("time [s] (dotted: the wheel centre passes the bin's front edge)")
    axes[0].legend(fontsize=7, ncol=4)
    axes[0].set_title("Hard terrain into sand (cf. seed Figs. 13-15)")
    fig.tight_layout()
    fig.savefig(os.path.join(args.dir, "time_series.png"), dpi=120)

    summary = os.path.join(args.dir, "sweep.csv")
    if os.path.exists(summary):
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(summary))]
        fig, ax = plt.subplots(figsize=(6, 4.5))
        s = [r["slip_cmd"] for r in rows]
        ax.errorbar(s, [r["sand_drawbar_pull_n"] for r in rows], yerr=[r["sand_drawbar_pull_n_sd"] for r in rows],
                    marker="o", capsize=3, label="sand (centre past the bin front + r)")
        stopped = [r for r in rows if not r["complete"]]
        if stopped:
            ax.plot([r["slip_cmd"] for r in stopped], [r["sand_drawbar_pull_n"] for r in stopped], "rx", ms=10,
                    label="pass stopped before its end")
        ax.plot(s, [r["hard_drawbar_pull_n"] for r in rows], marker="s", ls="--", label="hard strip (same passes)")
        ax.set_xlabel("slip [-]")
        ax.set_ylabel("drawbar pull [N]")
        ax.set_title("Drawbar pull against slip (cf. seed Fig. 16)")
        ax.grid(alpha=0.3)
        ax.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(args.dir, "drawbar_vs_slip.png"), dpi=120)

    fig, ax = plt.subplots(figsize=(6, 4.5))
    for k, (meta, rows) in enumerate(passes):
        sand = [r for r in rows if r["x_m"] >= args.bin_x]
        ax.plot([r["x_m"] - args.bin_x for r in sand], [1e3 * r["sinkage_m"] for r in sand], color=colour(k),
                label="s = %.1f" % meta["slip_cmd"])
    ax.set_xlabel("distance of the wheel centre past the bin's front edge [m]")
    ax.set_ylabel("sinkage [mm]")
    ax.set_title("Sinkage against distance (cf. seed Fig. 17)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.dir, "sinkage_vs_distance.png"), dpi=120)
    bed_figures(args)
    print("plot_sand_sweep: wrote the charts in %s" % args.dir)


def read_cloud(path):
    with open(path) as f:
        f.readline()
        return {int(r["id"]): {k: float(v) for k, v in r.items()} for r in csv.DictReader(f)}


def bed_figures(args):
    best = None
    for path in pass_csvs(args.dir):
        start, end = path + ".cloud_start.csv", path + ".cloud_end.csv"
        if not (os.path.exists(start) and os.path.exists(end)):
            continue
        try:
            meta, rows = sand_runs.load_pass(path)
        except (OSError, ValueError):
            continue
        if rows:
            if best is None or abs(meta["slip_cmd"] - args.figure_slip) < abs(best[0]["slip_cmd"] - args.figure_slip):
                best = (meta, rows, start, end)
    if best is None:
        print("plot_sand_sweep: no pass has its cloud files; no bed figures", file=sys.stderr)
        return
    meta, rows, start, end = best
    a, b = read_cloud(start), read_cloud(end)
    ids = [i for i in b if i in a]
    wheel_x, wheel_z, r = rows[-1]["x_m"], rows[-1]["z_m"], meta["wheel_radius"]
    fig, ax = plt.subplots(figsize=(9, 4))
    dz = [1e3 * (b[i]["z"] - a[i]["z"]) for i in ids]
    lim = max(1.0, max(abs(v) for v in dz)) if dz else 1.0
    sc = ax.scatter([b[i]["x"] for i in ids], [b[i]["y"] for i in ids], c=dz, s=4, cmap="coolwarm_r",
                    vmin=-lim, vmax=lim)
    fig.colorbar(sc, ax=ax, label="vertical displacement over the pass [mm]")
    ax.axvline(wheel_x, color="k", ls=":", lw=0.8)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("The bed after the pass at s = %.1f, from above\n(cf. seed Fig. 11; dotted: the wheel centre)"
                 % meta["slip_cmd"], fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(args.dir, "bed_top_view.png"), dpi=130)
    half = 0.25 * max(r, 0.05)
    sl = [i for i in ids if abs(b[i]["y"]) < half and abs(b[i]["x"] - wheel_x) < 2.0 * r]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    speed = [(b[i]["vx"] ** 2 + b[i]["vz"] ** 2) ** 0.5 for i in sl]
    q = ax.quiver([b[i]["x"] for i in sl], [b[i]["z"] for i in sl], [b[i]["vx"] for i in sl],
                  [b[i]["vz"] for i in sl], speed, cmap="viridis", scale=8.0, width=0.003)
    fig.colorbar(q, ax=ax, label="speed in the x-z plane [m/s]")
    ax.add_patch(plt.Circle((wheel_x, wheel_z), r, fill=False, color="k", lw=1.0))
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")
    ax.set_title("Particle velocities, slice |y| < %.0f mm, at the end of the pass at s = %.1f\n"
                 "(cf. seed Fig. 12)" % (1e3 * half, meta["slip_cmd"]), fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(args.dir, "bed_side_section.png"), dpi=130)


if __name__ == "__main__":
    main()
