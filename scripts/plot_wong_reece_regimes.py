#!/usr/bin/env python3
"""Charts the Wong-Reece model's regimes from a wong_reece_table grid (several loads and slips).

    plot_wong_reece_regimes.py GRID.csv OUT.png [--limit F] [--load W]

One panel per soil: slip across, load up, coloured by sinkage / radius. Grey: no answer (the soil does
not carry the load even with the whole radius sunk: the node refuses such a scene at set-up). The dashed
red line is sinkage = F r (the node's max_sinkage_fraction, default 0.5): beyond it the node stops with
an error instead of publishing. The black line is drawbar pull = 0; hatched where it is negative (the
wheel cannot even propel itself). The dotted line is the load W (default the seed's 1295 N).
Slip outside [0, 1) (a braked or reversed wheel) is outside the model: the node stops with an error.
"""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load(path):
    grid = {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            soil = r["soil"]
            w, s = float(r["load_n"]), float(r["slip"])
            ok = r["answer"] == "yes"
            grid.setdefault(soil, {})[(w, s)] = (float(r["sinkage_fraction"]) if ok else math.nan,
                                                 float(r["drawbar_pull_n"]) if ok else math.nan)
    if not grid:
        sys.exit(f"plot_wong_reece_regimes: {path} holds no cells")
    return grid


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("csv")
    ap.add_argument("png")
    ap.add_argument("--limit", type=float, default=0.5)
    ap.add_argument("--load", type=float, default=1295.0)
    a = ap.parse_args()
    grid = load(a.csv)
    soils = list(grid)
    fig, axes = plt.subplots(1, len(soils), figsize=(5.0 * len(soils), 4.6), squeeze=False)
    mesh = None
    for ax, soil in zip(axes[0], soils):
        cells = grid[soil]
        loads = sorted({w for w, _ in cells})
        slips = sorted({s for _, s in cells})
        z = np.array([[cells.get((w, s), (math.nan, math.nan))[0] for s in slips] for w in loads])
        dp = np.array([[cells.get((w, s), (math.nan, math.nan))[1] for s in slips] for w in loads])
        ax.set_facecolor("0.75")  # no answer
        mesh = ax.pcolormesh(slips, loads, np.ma.masked_invalid(z), shading="nearest", cmap="viridis",
                             vmin=0.0, vmax=1.0)
        if len(slips) > 1 and len(loads) > 1:
            if np.nanmax(z) > a.limit > np.nanmin(z):
                ax.contour(slips, loads, np.ma.masked_invalid(z), levels=[a.limit], colors="red",
                           linestyles="--", linewidths=1.5)
            if np.nanmax(dp) > 0 > np.nanmin(dp):
                ax.contour(slips, loads, np.ma.masked_invalid(dp), levels=[0.0], colors="black", linewidths=1.5)
            if np.nanmin(dp) < 0:  # hatched: the wheel cannot propel itself
                ax.contourf(slips, loads, np.ma.masked_invalid(dp), levels=[np.nanmin(dp) - 1.0, 0.0],
                            colors="none", hatches=["//"])
        ax.axhline(a.load, color="white", linestyle=":", linewidth=1.5)
        ax.set_yscale("log")
        ax.set_xlabel("slip s")
        ax.set_ylabel("vertical load W [N]")
        ax.set_title(soil)
    fig.subplots_adjust(bottom=0.2, top=0.88, left=0.06, right=0.9, wspace=0.3)
    fig.colorbar(mesh, cax=fig.add_axes([0.92, 0.2, 0.012, 0.68]), label="sinkage / radius")
    handles = [plt.Line2D([], [], color="red", linestyle="--", label=f"sinkage = {a.limit:g} r: the node stops"),
               plt.Line2D([], [], color="black", label="drawbar pull = 0 (hatched: negative)"),
               plt.Line2D([], [], color="0.4", linestyle=":", label=f"load {a.load:g} N"),
               plt.Rectangle((0, 0), 1, 1, color="0.75", label="no answer: the soil does not carry the load")]
    fig.legend(handles=handles, loc="lower center", ncol=4, fontsize=8, frameon=False)
    fig.suptitle("Wong-Reece regimes (wheel as in the CSV's run; slip outside [0, 1) is refused)")
    fig.savefig(a.png, dpi=110)
    print(f"plot_wong_reece_regimes: wrote {a.png}")


if __name__ == "__main__":
    main()
