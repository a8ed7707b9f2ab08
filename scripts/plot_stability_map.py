#!/usr/bin/env python3
"""Charts the DEM stability map written by stability_map (tools/stability_map.cc).

    plot_stability_map.py MAP.csv OUT.png [--youngs E]

One panel per radius: time step against Young's modulus, each cell marked by its outcome (stable and
accurate, stable but the collision badly resolved, or the guard that stopped it), with the Rayleigh
time, the Hertz collision time and the largest step the engine's check allows drawn in, and the seed's
own point (E = 75 GPa, dt = 1e-5 s, R = 5 mm). A last panel is time step against radius at one modulus
(--youngs, default the one nearest 1e8 Pa). "Accurate" means the head-on restitution is within 0.05 of
the 0.5 asked for.
"""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FAILED = {"overlap": "overlap guard", "speed": "speed guard", "energy": "energy guard",
          "nonfinite": "NaN", "domain": "left domain", "other": "other guard", "refused": "refused"}
FAIL_MARKER = {"overlap": "s", "speed": "^", "energy": "x", "nonfinite": "X", "domain": "D",
               "other": "*", "refused": "P"}


def load(path):
    rows = []
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            for k in ("youngs_pa", "radius_m", "dt_s", "rayleigh_s", "hertz_s", "max_dt_s", "restitution"):
                r[k] = float(r[k])
            rows.append(r)
    if not rows:
        sys.exit(f"plot_stability_map: {path} holds no cells")
    return rows


def accurate(r):
    return r["outcome"] == "stable" and not math.isnan(r["restitution"]) and abs(r["restitution"] - 0.5) <= 0.05


def mark(ax, rows, xkey):
    seen = set()

    def put(x, y, **kw):
        label = kw.pop("label")
        ax.scatter([x], [y], label=None if label in seen else label, **kw)
        seen.add(label)

    for r in rows:
        x, y = r[xkey], r["dt_s"]
        if accurate(r):
            put(x, y, marker="o", color="tab:green", s=40, label="stable, e within 0.05")
        elif r["outcome"] == "stable":
            put(x, y, marker="o", facecolors="none", edgecolors="tab:orange", s=40,
                label="stable, collision badly resolved")
        else:
            put(x, y, marker=FAIL_MARKER.get(r["outcome"], "*"), color="tab:red", s=40,
                label=FAILED.get(r["outcome"], r["outcome"]))


def limits(ax, rows, xkey):
    by_x = {}
    for r in rows:
        by_x[r[xkey]] = r
    xs = sorted(by_x)
    ax.plot(xs, [by_x[x]["rayleigh_s"] for x in xs], "k-", lw=1, label="Rayleigh time t_R")
    ax.plot(xs, [by_x[x]["hertz_s"] for x in xs], "b--", lw=1, label="Hertz collision time t_H")
    ax.plot(xs, [by_x[x]["max_dt_s"] for x in xs], "k:", lw=1.5, label="largest step the check allows")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("csv")
    ap.add_argument("png")
    ap.add_argument("--youngs", type=float, default=None)
    a = ap.parse_args()
    rows = load(a.csv)
    radii = sorted({r["radius_m"] for r in rows})
    moduli = sorted({r["youngs_pa"] for r in rows})
    e_fixed = a.youngs if a.youngs else min(moduli, key=lambda e: abs(math.log10(e) - 8))
    panels = len(radii) + (1 if len(radii) > 1 else 0)
    fig, axes = plt.subplots(1, panels, figsize=(5.2 * panels, 4.8), squeeze=False)
    for ax, radius in zip(axes[0], radii):
        sub = [r for r in rows if r["radius_m"] == radius]
        limits(ax, sub, "youngs_pa")
        mark(ax, sub, "youngs_pa")
        if abs(radius - 0.005) < 1e-9:
            ax.scatter([7.5e10], [1e-5], marker="*", s=260, facecolors="none", edgecolors="purple", lw=1.5,
                       label="the seed (75 GPa, 1e-5 s)", zorder=5)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("Young's modulus E [Pa]")
        ax.set_ylabel("time step dt [s]")
        ax.set_title(f"smallest radius {radius * 1e3:g} mm")
        ax.grid(True, which="major", alpha=0.3)
    if panels > len(radii):
        ax = axes[0][-1]
        sub = [r for r in rows if r["youngs_pa"] == e_fixed]
        limits(ax, sub, "radius_m")
        mark(ax, sub, "radius_m")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("smallest radius [m]")
        ax.set_ylabel("time step dt [s]")
        ax.set_title(f"E = {e_fixed:g} Pa")
        ax.grid(True, which="major", alpha=0.3)
    handles, labels = {}, []
    for ax in axes[0]:
        for h, l in zip(*ax.get_legend_handles_labels()):
            if l not in handles:
                handles[l] = h
                labels.append(l)
    fig.legend([handles[l] for l in labels], labels, loc="lower center", ncol=4, fontsize=8, frameon=False)
    fig.suptitle("DEM stability map: a pile thrown onto a mesh floor, and one head-on impact")
    fig.tight_layout(rect=(0, 0.12, 1, 0.95))
    fig.savefig(a.png, dpi=110)
    print(f"plot_stability_map: wrote {a.png} ({len(rows)} cells)")


if __name__ == "__main__":
    main()
