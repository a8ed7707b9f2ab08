#!/usr/bin/env python3
"""The oscillations of a pass on the sand: spectral peaks of the wheel centre's height and the vertical force.

  pass_spectrum.py PASS.csv [PASS.csv ...] [--from-x 0.05] [--to-x 0.4]

For each pass CSV (written by pass_controller.py) it takes the samples with the wheel centre between
--from-x and --to-x, removes a quadratic trend from the height z and the vertical force P, and prints
the frequency of the largest peak of each (a periodogram from 1 to 40 Hz in 0.1 Hz steps; the window's
own resolution is 1 / its duration, printed too) with the wavelength it makes at the pass's mean speed,
and the correlation of z with P. A rig's vertical mode (the suspended mass on the sand's stiffness)
moves with the rig's mass (rig.vertical_mass_kg) as 1 / sqrt(m); a feature of the bed keeps its
wavelength (docs/validation.md).
"""
import argparse
import math

import numpy as np

from fedem_terramechanics import sand_runs  # noqa: E402


def peak(t, v, freqs):
    power = np.abs(np.exp(-2j * np.pi * np.outer(freqs, t)) @ v) * 2.0 / len(t)
    k = int(np.argmax(power))
    return freqs[k], power[k]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("passes", nargs="+")
    ap.add_argument("--from-x", type=float, default=0.05)
    ap.add_argument("--to-x", type=float, default=0.4)
    args = ap.parse_args()
    freqs = np.arange(1.0, 40.0, 0.1)
    for path in args.passes:
        try:
            _, rows = sand_runs.load_pass(path)
        except (OSError, ValueError) as e:
            raise SystemExit("pass_spectrum: %s: %s" % (path, e))
        rows = [r for r in rows if args.from_x <= r["x_m"] <= args.to_x]
        if len(rows) < 10:
            raise SystemExit("pass_spectrum: %s: %d samples between x = %g and %g m (needs 10)" %
                             (path, len(rows), args.from_x, args.to_x))
        t = np.array([r["time_s"] for r in rows])
        x = np.array([r["x_m"] for r in rows])
        z = np.array([r["z_m"] for r in rows])
        p = np.array([r["normal_force_n"] for r in rows])
        z -= np.polyval(np.polyfit(t, z, 2), t)
        p -= np.polyval(np.polyfit(t, p, 2), t)
        speed = np.polyfit(t, x, 1)[0]
        fz, az = peak(t, z, freqs)
        fp, ap_ = peak(t, p, freqs)
        span = t[-1] - t[0]
        corr = float(np.corrcoef(z, p)[0, 1]) if z.std() > 0 and p.std() > 0 else math.nan
        print("%s: %.2f s (resolution %.1f Hz), %.3f m/s; height: %.1f Hz, %.2f mm, wavelength %.3f m; "
              "force: %.1f Hz, %.0f N; corr(z, P) %.2f" %
              (path, span, 1.0 / span, speed, fz, 1e3 * az, speed / fz, fp, ap_, corr))


if __name__ == "__main__":
    main()
