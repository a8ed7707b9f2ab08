"""Reading and adding up the node's cost profiles (node.profile_file, core/rig/run_profile.h).

A profile is a CSV with a row per stage of the pass (start_up, hard_ground, entering, steady), a total
row, the node's own rows (node_lock_step_wait, node_checkpoints, node_ros_and_rest) and a run row (the
whole wall time). Columns: stage, sim_s, steps, wall_s, particle_steps, ns_per_particle_step, then the
terrain's parts (lists_s, active_s, pairs_s, surfaces_s, integrate_s, guards_s) and rest_s.
"""
import csv

STAGES = ("start_up", "hard_ground", "entering", "steady")
PARTS = ("lists_s", "active_s", "pairs_s", "surfaces_s", "integrate_s", "guards_s", "rest_s")
NODE_ROWS = ("node_lock_step_wait", "node_checkpoints", "node_ros_and_rest")
SUMMED = ("sim_s", "steps", "wall_s", "particle_steps") + PARTS


def read(path):
    """{row name: {column: float}}; ValueError naming the file for one that is not a profile."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows or "stage" not in rows[0] or "wall_s" not in rows[0]:
        raise ValueError("%s: not a cost profile (no stage and wall_s columns)" % path)
    out = {}
    for r in rows:
        try:
            out[r["stage"]] = {k: float(v) for k, v in r.items() if k != "stage"}
        except (TypeError, ValueError):
            raise ValueError("%s: row %r has a value that is not a number" % (path, r.get("stage")))
    missing = [s for s in STAGES + ("total", "run") if s not in out]
    if missing:
        raise ValueError("%s: rows %s missing" % (path, ", ".join(missing)))
    return out


def add(profiles):
    """The sum of several runs' profiles (the sweep's cost), row by row."""
    total = {}
    for p in profiles:
        for name, row in p.items():
            acc = total.setdefault(name, {k: 0.0 for k in SUMMED})
            for k in SUMMED:
                acc[k] += row.get(k, 0.0)
    return total


def write(path, profile):
    """Writes a sum of profiles (add) as a CSV of its summed columns, a row per stage."""
    with open(path, "w") as f:
        f.write("stage," + ",".join(SUMMED) + "\n")
        for name, row in profile.items():
            f.write(name + "," + ",".join(repr(row[c]) for c in SUMMED) + "\n")


def table(profile):
    """Lines: each stage's simulated time, wall time and share, particle-steps, ns per particle-step,
    and its wall time by part; then the node's own share and the whole run."""
    run = profile["run"]["wall_s"] or float("nan")
    head = "  %-24s %7s %8s %6s %14s %8s" % ("stage", "sim s", "wall s", "share", "particle-steps", "ns/p-s")
    head += "".join(" %9s" % p[:-2] for p in PARTS)
    lines = [head]
    for name in STAGES + ("total",) + NODE_ROWS + ("run",):
        r = profile.get(name)
        if r is None:
            continue
        ps = r["particle_steps"]
        line = "  %-24s %7.3f %8.1f %5.1f%% %14.4g %8s" % (
            name, r["sim_s"], r["wall_s"], 100.0 * r["wall_s"] / run, ps,
            "%.1f" % (1e9 * r["wall_s"] / ps) if ps > 0 else "-")
        if name in STAGES + ("total",):
            line += "".join(" %9.1f" % r[p] for p in PARTS)
        lines.append(line)
    return lines
