#!/usr/bin/env python3
"""Charts of a sand sweep (scripts/sand_sweep.py), headless, as PNG in the sweep's folder:

  time_series.png      vertical reaction P, drawbar pull N and sinkage against time for every pass, the
                       hard-to-sand transition (the wheel centre over the bin's front edge) marked
                       (the seed's Figs. 13-15)
  drawbar_vs_slip.png  mean drawbar pull on the sand and on the hard strip against slip, with the spread
                       (the seed's Fig. 16)
  sinkage_vs_distance.png  sinkage against the distance travelled on the sand, one line per slip
                       (the seed's Fig. 17)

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

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sand_runs  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dir")
    ap.add_argument("--bin-x", type=float, default=0.0, help="x of the bin's front edge [m]")
    args = ap.parse_args()
    passes = []
    for path in sorted(glob.glob(os.path.join(args.dir, "pass_s*.csv"))):
        if "_region_x" in path:  # the region-doubling check's passes
            continue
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
    print("plot_sand_sweep: wrote time_series.png, drawbar_vs_slip.png, sinkage_vs_distance.png in %s" % args.dir)


if __name__ == "__main__":
    main()
