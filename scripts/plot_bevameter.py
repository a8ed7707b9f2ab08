#!/usr/bin/env python3
"""Charts of a virtual bevameter run (tools/bevameter): DIR/bevameter.png.

Left: pressure against sinkage per plate with the fitted Bekker curve p = (k_c / b + k_phi) z^n.
Right: shear stress against displacement per normal pressure with the fitted Janosi-Hanamoto curve.

    /usr/bin/python3 scripts/plot_bevameter.py DIR
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402


def rows(path):
    with open(path) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    d = sys.argv[1]
    plates, shears = rows(os.path.join(d, "plate_sinkage.csv")), rows(os.path.join(d, "shear.csv"))
    with open(os.path.join(d, "wong_reece_fit.yaml")) as f:
        fit = yaml.safe_load(f)["terrain"]["wong_reece"]["custom"]
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    for w in sorted({r["width_m"] for r in plates}):
        pts = [r for r in plates if r["width_m"] == w]
        line, = a.plot([1e3 * r["sinkage_m"] for r in pts], [1e-3 * r["pressure_pa"] for r in pts], ".", ms=2,
                       label="DEM, b = %.0f mm" % (1e3 * w))
        zs = [z for z in (r["sinkage_m"] for r in pts) if z > 0]
        zs = [max(zs) * k / 50.0 for k in range(1, 51)]
        a.plot([1e3 * z for z in zs], [1e-3 * (fit["k_c"] / w + fit["k_phi"]) * z ** fit["n"] for z in zs], "-",
               color=line.get_color())
    a.set_xlabel("sinkage z [mm]")
    a.set_ylabel("plate pressure p [kPa]")
    a.set_title("Bekker fit: n = %.2f, k_c = %.3g, k_phi = %.3g" % (fit["n"], fit["k_c"], fit["k_phi"]), fontsize=9)
    a.legend(fontsize=8)
    tan_phi = math.tan(math.radians(fit["friction_angle_deg"]))
    for s in sorted({r["normal_pressure_pa"] for r in shears}):
        pts = [r for r in shears if r["normal_pressure_pa"] == s]
        line, = b.plot([1e3 * r["displacement_m"] for r in pts], [1e-3 * r["shear_stress_pa"] for r in pts], ".",
                       ms=2, label="DEM, sigma = %.0f kPa" % (1e-3 * s))
        sigma = sum(r["normal_stress_pa"] for r in pts) / len(pts)
        tau_max = fit["cohesion_pa"] + sigma * tan_phi
        js = [max(r["displacement_m"] for r in pts) * k / 50.0 for k in range(51)]
        b.plot([1e3 * j for j in js], [1e-3 * tau_max * (1 - math.exp(-j / fit["shear_modulus_m"])) for j in js],
               "-", color=line.get_color())
    b.set_xlabel("shear displacement j [mm]")
    b.set_ylabel("shear stress tau [kPa]")
    b.set_title("Janosi-Hanamoto fit: c = %.0f Pa, phi = %.1f deg, K = %.1f mm"
                % (fit["cohesion_pa"], fit["friction_angle_deg"], 1e3 * fit["shear_modulus_m"]), fontsize=9)
    b.legend(fontsize=8)
    fig.tight_layout()
    out = os.path.join(d, "bevameter.png")
    fig.savefig(out, dpi=110)
    print("wrote", out)


if __name__ == "__main__":
    main()
