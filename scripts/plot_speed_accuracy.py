#!/usr/bin/env python3
"""Charts the speed-accuracy matrix (scripts/speed_accuracy.py): cost against error, Pareto front marked.

  plot_speed_accuracy.py DIR [--reference dem_full] [--out DIR/speed_accuracy.png]

Two panels, drawbar pull and sinkage: x the cost (wall seconds per simulated second on the machine
that ran the matrix, log scale), y the RMS error over the slips against the reference variant (the drawbar-pull panel also shows the
reference's own standard error, below which differences are noise). The
Pareto front joins the variants that no other variant beats on both cost and error. Headless (Agg).
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def pareto(points):
    """The points not dominated in (cost, error): sorted by cost, each with a lower error than all cheaper."""
    front, best = [], float("inf")
    for p in sorted(points, key=lambda p: (p[0], p[1])):
        if p[1] < best:
            front.append(p)
            best = p[1]
    return front


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir")
    ap.add_argument("--reference", default="dem_full")
    ap.add_argument("--out", default="")
    args = ap.parse_args()
    rows = list(csv.DictReader(open(os.path.join(args.dir, "summary.csv"))))
    if not rows:
        raise SystemExit("plot_speed_accuracy: %s/summary.csv has no rows" % args.dir)
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8))
    panels = (("dp_rms_error_vs_%s_n" % args.reference, 1.0, "drawbar pull: RMS error [N]"),
              ("sinkage_rms_error_vs_%s_m" % args.reference, 1e3, "sinkage: RMS error [mm]"))
    for ax, (key, scale, label) in zip(axes, panels):
        points = []
        for r in rows:
            cost, err = float(r["cost_wall_per_sim_s"]), float(r[key]) * scale
            if cost != cost or err != err:  # NaN: no pass or no reference at these slips
                continue
            points.append((cost, err, r["variant"]))
            ax.scatter([cost], [err], s=40, zorder=3)
            ax.annotate("%s\n(%s particles)" % (r["variant"], r["particles"]) if r["particles"] != "0" else r["variant"],
                        (cost, err), textcoords="offset points", xytext=(6, 4), fontsize=8)
        ref = [r for r in rows if r["variant"] == args.reference]
        if key.startswith("dp_") and ref and "dp_rms_standard_error_n" in ref[0]:
            floor = float(ref[0]["dp_rms_standard_error_n"])
            ax.axhline(floor, color="0.5", ls=":", lw=1,
                       label="the reference's own standard error (%.0f N)" % floor)
        front = pareto(points)
        if len(front) > 1:
            ax.step([p[0] for p in front], [p[1] for p in front], where="post", color="k", lw=1, ls="--",
                    label="Pareto front", zorder=2)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(loc="upper right", fontsize=8)
        ax.set_xscale("log")
        ax.set_xlabel("cost: wall seconds per simulated second")
        ax.set_ylabel(label + " against " + args.reference)
        ax.grid(True, which="both", alpha=0.3)
    fig.suptitle("Speed against accuracy on the same wheel, load and slips (%s)" % os.path.basename(os.path.abspath(args.dir)))
    fig.tight_layout()
    out = args.out or os.path.join(args.dir, "speed_accuracy.png")
    fig.savefig(out, dpi=110)
    print("wrote %s" % out)


if __name__ == "__main__":
    main()
