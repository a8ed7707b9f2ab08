#!/usr/bin/env python3
"""The seed's Fig. 9: total potential and kinetic energy of the bed during consolidation, from the
CSV that make_bed --energy-csv writes. Headless. Usage: plot_energy.py energy.csv out.png"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

rows = list(csv.DictReader(open(sys.argv[1])))
t = [float(r["time_s"]) for r in rows]
pe = [float(r["potential_j"]) for r in rows]
ke = [float(r["kinetic_j"]) for r in rows]
fig, ax = plt.subplots(figsize=(7, 4))
ax.plot(t, [p - pe[-1] for p in pe], label="potential energy above the final value")
ax.plot(t, ke, label="kinetic energy")
ax.set_xlabel("time [s]")
ax.set_ylabel("energy [J]")
ax.set_yscale("symlog", linthresh=1e-4)
ax.grid(True, alpha=0.3)
ax.legend()
ax.set_title("consolidation under self-weight")
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=110)
print("wrote", sys.argv[2])
