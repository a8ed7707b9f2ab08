"""Reading and summarising pass CSVs (scripts/pass_controller.py) of the hard-terrain-to-sand experiment.

A pass starts on the hard strip and drives into the bin, whose front edge is at x = bin_x (the scene's
terrain.dem.bin_lo_m[0]). Its samples split into
  hard: the wheel centre before bin_x - margin, after the first `settle_s` of driving (the step from
        standing to the commanded motion), and
  sand: the wheel centre past bin_x + r (the whole contact patch over the sand; the seed's "sand part").
"""
import csv
import math

# A pass CSV's columns, after its '# slip_cmd=...' line: scripts/pass_controller.py and
# scripts/cosim_rig_client.py write them, load_pass reads them.
PASS_COLUMNS = ("time_s,x_m,z_m,phase,slip,angular_velocity_rad_s,linear_velocity_m_s,normal_force_n,"
                "drawbar_pull_n,gross_traction_n,resistance_n,driving_torque_nm,sinkage_m,contacts")


def load_pass(path):
    """Returns (meta, rows): meta from the '# key=value ...' line, rows as dicts of floats."""
    meta, rows = {}, []
    with open(path) as f:
        first = f.readline()
        if not first.startswith("#"):
            raise ValueError("%s: not a pass CSV (no '# slip_cmd=...' line)" % path)
        for item in first[1:].split():
            k, _, v = item.partition("=")
            meta[k] = float(v)
        for r in csv.DictReader(f):
            rows.append({k: (v if k == "phase" else float(v)) for k, v in r.items()})
    if "slip_cmd" not in meta or "wheel_radius" not in meta:
        raise ValueError("%s: header lacks slip_cmd or wheel_radius" % path)
    return meta, rows


def mean_sd(values):
    n = len(values)
    if n == 0:
        return math.nan, math.nan
    m = sum(values) / n
    return m, math.sqrt(sum((v - m) ** 2 for v in values) / n)


def split(rows, bin_x, radius, margin=0.02, settle_s=0.05):
    if not rows:
        return [], []
    t0 = rows[0]["time_s"]
    hard = [r for r in rows if r["x_m"] < bin_x - margin and r["time_s"] >= t0 + settle_s]
    sand = [r for r in rows if r["x_m"] >= bin_x + radius]
    return hard, sand


def summarise(path, bin_x, complete=True):
    """Means and spreads of one pass; `complete` False marks a pass that stopped before its end."""
    meta, rows = load_pass(path)
    hard, sand = split(rows, bin_x, meta["wheel_radius"])
    out = {"slip_cmd": meta["slip_cmd"], "complete": 1 if complete else 0, "samples_hard": len(hard),
           "samples_sand": len(sand)}
    for name, part in (("hard", hard), ("sand", sand)):
        for key, col in (("drawbar_pull_n", "drawbar_pull_n"), ("normal_force_n", "normal_force_n"),
                         ("torque_nm", "driving_torque_nm"), ("sinkage_m", "sinkage_m"), ("slip", "slip")):
            m, sd = mean_sd([r[col] for r in part])
            out["%s_%s" % (name, key)] = m
            out["%s_%s_sd" % (name, key)] = sd
    out["sinkage_end_m"] = rows[-1]["sinkage_m"] if rows else math.nan
    out["x_end_m"] = rows[-1]["x_m"] if rows else math.nan
    out["sand_distance_m"] = (rows[-1]["x_m"] - bin_x) if rows else math.nan
    out["simulated_s"] = rows[-1]["time_s"] if rows else math.nan  # the node's clock starts at 0
    out["wall_s"] = math.nan  # the pass's wall time, when the runner knows it
    out["removed_particles"] = int(meta.get("removed_particles", 0))  # by the guards (older CSVs: 0)
    return out


SUMMARY_COLUMNS = ["slip_cmd", "complete", "hard_slip", "sand_slip", "hard_drawbar_pull_n", "hard_drawbar_pull_n_sd",
                   "hard_normal_force_n", "sand_drawbar_pull_n", "sand_drawbar_pull_n_sd", "sand_normal_force_n",
                   "sand_normal_force_n_sd", "sand_torque_nm", "sand_sinkage_m", "sinkage_end_m",
                   "sand_distance_m", "samples_hard", "samples_sand", "simulated_s", "wall_s", "removed_particles"]


def write_summary(path, summaries):
    with open(path, "w") as f:
        f.write(",".join(SUMMARY_COLUMNS) + "\n")
        for s in summaries:
            f.write(",".join(repr(s[c]) for c in SUMMARY_COLUMNS) + "\n")


def table(summaries):
    lines = ["  slip | hard: N [N]   P [N] | sand: N [N]  sd [N]   P [N]  sd [N]  torque [N m]  sinkage [mm]"
             "  at end [mm]",
             "  -----+---------------------+-----------------------------------------------------------------"
             "------------"]
    for s in summaries:
        lines.append("  %4.2f | %10.1f %7.1f | %10.1f %7.1f %7.1f %7.1f %13.1f %13.1f %12.1f%s%s" % (
            s["slip_cmd"], s["hard_drawbar_pull_n"], s["hard_normal_force_n"], s["sand_drawbar_pull_n"],
            s["sand_drawbar_pull_n_sd"], s["sand_normal_force_n"], s["sand_normal_force_n_sd"], s["sand_torque_nm"],
            1e3 * s["sand_sinkage_m"], 1e3 * s["sinkage_end_m"],
            "" if s["complete"] else "  STOPPED at x = %.3f m" % s["x_end_m"],
            "  (%d removed)" % s["removed_particles"] if s.get("removed_particles") else ""))
    return "\n".join(lines)
