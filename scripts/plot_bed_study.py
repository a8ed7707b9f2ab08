#!/usr/bin/env python3
"""Chart of the bed-generation study (the seed's Fig. 6): generation time against sphere count for
Han-Feng-Owen, the hierarchical method and DEM pouring, with packing fractions. Headless (Agg).
Usage: plot_bed_study.py bed_study.csv out.png"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    rows = list(csv.DictReader(open(sys.argv[1])))
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
    styles = {"han_feng_owen": ("o-", "Han, Feng & Owen (2005)"), "hierarchical": ("s-", "hierarchical (seed)"),
              "dem_pour": ("^--", "DEM pouring")}
    for method, (style, label) in styles.items():
        pts = sorted((int(r["count"]), float(r["seconds"]), float(r["packing_fraction"]), r["box"])
                     for r in rows if r["method"] == method)
        if not pts:
            continue
        ax1.plot([p[0] for p in pts], [p[1] for p in pts], style, label=label)
        ax2.plot([p[0] for p in pts], [p[2] for p in pts], style, label=label)
    ax1.set_xlabel("spheres")
    ax1.set_ylabel("wall time [s]")
    ax1.set_xscale("log")
    ax1.set_yscale("log")
    ax1.set_title("generation time (one thread; 93,024 in the 1500x480x280 mm bin)")
    ax1.grid(True, which="both", alpha=0.3)
    ax1.legend()
    ax2.set_xlabel("spheres")
    ax2.set_ylabel("packing fraction of the dense part")
    ax2.set_xscale("log")
    ax2.set_title("packing fraction")
    ax2.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=110)
    print("wrote", sys.argv[2])


if __name__ == "__main__":
    main()
