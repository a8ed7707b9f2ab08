#!/usr/bin/env python3
"""Two slip sweeps side by side: the sand part's drawbar pull, vertical reaction, torque and sinkage of
each at every slip both ran, their differences, and the RMS of the differences over the slips.

  compare_sweeps.py A_DIR B_DIR [--names A,B] [--csv OUT.csv]

A_DIR and B_DIR hold scripts/sand_sweep.py's sweep.csv (e.g. a sweep in process and the same sweep
through the co-simulation interface, sand_sweep.py --cosim). Exit 1 when they share no slip.
"""
import argparse
import csv
import math
import os
import sys

QUANTITIES = (("sand_drawbar_pull_n", "drawbar pull N", 1.0), ("sand_normal_force_n", "vertical force N", 1.0),
              ("sand_torque_nm", "torque N m", 1.0), ("sand_sinkage_m", "sinkage mm", 1e3))


def read(folder):
    path = os.path.join(folder, "sweep.csv")
    try:
        with open(path) as f:
            return {float(r["slip_cmd"]): {k: float(v) for k, v in r.items()} for r in csv.DictReader(f)}
    except (OSError, KeyError, ValueError) as e:
        raise SystemExit("compare_sweeps: cannot read %s: %s" % (path, e))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--names", default="A,B")
    ap.add_argument("--csv", default="")
    args = ap.parse_args()
    na, nb = (args.names.split(",") + ["B"])[:2]
    a, b = read(args.a), read(args.b)
    slips = sorted(set(a) & set(b))
    if not slips:
        print("compare_sweeps: %s and %s share no slip" % (args.a, args.b), file=sys.stderr)
        return 1
    rows, sq = [], {q: 0.0 for q, _, _ in QUANTITIES}
    print("  slip" + "".join("   %s: %s / %s / diff" % (label, na, nb) for _, label, _ in QUANTITIES))
    for s in slips:
        row = {"slip": s}
        line = "  %4.2f" % s
        for q, label, scale in QUANTITIES:
            va, vb = scale * a[s][q], scale * b[s][q]
            row[q + "_" + na], row[q + "_" + nb], row[q + "_diff"] = va, vb, vb - va
            sq[q] += (vb - va) ** 2
            line += "   %*.1f / %.1f / %+.1f" % (len(label) + 2, va, vb, vb - va)
        rows.append(row)
        print(line)
    print("  RMS difference over %d slips: %s" % (len(slips), ", ".join(
        "%s %.1f" % (label, math.sqrt(sq[q] / len(slips))) for q, label, _ in QUANTITIES)))
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
