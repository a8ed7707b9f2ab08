#!/usr/bin/env python3
"""The seed's slip sweep on a sand-bin scene: one independent pass per slip, all from the same bed.

  sand_sweep.py [--config SCENE.yaml] [--slips 0,0.1,...] [--jobs J] [--end-x X] [--angular-velocity W]
                [--out DIR] [--bags]
                [--resume] [--checkpoint-period S] [--cosim PERIOD]

Each pass is its own roslaunch of launch/sand_bin.launch (its own ROS master on its own port, so passes
run one after another or J at a time side by side, the slowest (highest slip) first; each gets
cores / J OpenMP threads, and once none is left to start, those still running share the freed cores
(node.threads; a pass's results do not depend on its threads). Each loads
the consolidated bed named by the scene, settles the wheel on the hard strip under its load, drives at
w and v = (1 - s) r w into the sand until the centre reaches --end-x, and writes DIR/pass_s<slip>.csv
(and a rosbag with --bags). Then the passes are summarised (fedem_terramechanics.sand_runs): a table here and
DIR/sweep.csv. Exit 0 when every pass finished, 1 otherwise (naming the failed passes and their logs).
Each pass checkpoints its simulator (DIR/pass_<slip>_checkpoint.bin) and journals its rows
(<csv>.partial); --resume, after a sweep was killed, keeps the passes that finished and continues the
others from their checkpoints, with the results an uninterrupted sweep gives. With --cosim PERIOD
each pass runs through the co-simulation interface instead (launch/cosim.launch: terrain_node and the
reference client's rig, docs/cosim.md), writing the same CSV.
Needs the ROS environment (scripts/setup.sh).
"""
import argparse
import os
import re
import subprocess
import sys
import threading
import time
import xmlrpc.client

import rospkg
import yaml

from fedem_terramechanics import cost_profile, paths, sand_runs  # noqa: E402


def bin_front(config):
    """Where the soft ground begins (the DEM bin's front wall, or the Wong-Reece soil's start), and the model."""
    with open(config) as f:
        scene = yaml.safe_load(f)
    try:
        model = scene["terrain"]["model"]
        if model == "wong_reece":
            return float(scene["terrain"]["wong_reece"]["x_start_m"]), model
        return float(scene["terrain"]["dem"]["bin_lo_m"][0]), model
    except (KeyError, TypeError, IndexError):
        raise SystemExit("sand_sweep: %s has no terrain.dem.bin_lo_m or terrain.wong_reece.x_start_m "
                         "(not a sand-bin scene)" % config)


def run_pass(job, args, port, threads, lock, results):
    slip, scale = job
    tag = "s%.2f" % slip + ("" if scale == 1 else "_region_x%g" % scale)
    csv = os.path.join(args.out, "pass_%s.csv" % tag)
    log = os.path.join(args.out, "pass_%s.log" % tag)
    checkpoint = os.path.join(args.out, "pass_%s_checkpoint.bin" % tag)
    if args.resume and _finished(csv, args.end_x) and not os.path.exists(csv + ".partial"):
        with lock:
            results[job] = (True, csv, log, 0.0)
            print("  pass %s finished before: kept" % tag, flush=True)
        return
    stale = [csv, csv + ".cloud_end.csv", csv + ".profile.csv"]
    if not args.resume:
        stale += [csv + ".cloud_start.csv", csv + ".partial", checkpoint]
    for path in stale:
        if os.path.exists(path):
            os.remove(path)
    cmd = ["roslaunch", "-p", str(port), "fedem_terramechanics", "sand_bin.launch", "config:=" + args.config,
           "slip:=%r" % slip, "end_x:=%r" % args.end_x, "max_time:=%r" % args.max_time, "csv:=" + csv,
           "state_file:=" + os.path.join(args.out, "pass_%s_state.bin" % tag), "checkpoint_file:=" + checkpoint,
           "resume:=%s" % ("true" if args.resume else "false")]
    if args.cosim:  # the same pass, the rig outside the terrain node (docs/cosim.md)
        cmd = ["roslaunch", "-p", str(port), "fedem_terramechanics", "cosim.launch", "config:=" + args.config,
               "client:=true", "slip:=%r" % slip, "end_x:=%r" % args.end_x, "max_time:=%r" % args.max_time,
               "csv:=" + csv, "period:=%r" % args.cosim]
    if args.checkpoint_period is not None:
        cmd.append("checkpoint_period:=%r" % args.checkpoint_period)
    if args.urdf:
        cmd.append("urdf:=" + os.path.abspath(args.urdf))
    if args.angular_velocity is not None:
        cmd.append("angular_velocity:=%r" % args.angular_velocity)
    if args.bed:
        cmd.append("bed:=" + args.bed)
    if args.bags:
        bag = os.path.join(args.out, "pass_%s.bag" % tag)
        if args.resume and os.path.exists(bag + ".active"):  # the killed run's part (docs/node.md)
            print("  pass %s: %s.active is the killed run's bag (rosbag reindex recovers it); this run "
                  "records the rest to %s" % (tag, bag, bag), flush=True)
        cmd.append("bag:=" + bag)
    if args.region:
        cmd += ["region:=true", "region_behind:=%r" % (scale * args.region[0]),
                "region_ahead:=%r" % (scale * args.region[1])]
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port, OMP_NUM_THREADS=str(threads))
    start = time.time()
    with open(log, "a" if args.resume else "w") as lf:
        proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env, text=True)
        for line in proc.stdout:
            lf.write(line)
            if line.startswith("pass s=") or "[FATAL]" in line or "run stopped" in line:
                with lock:
                    print("  " + line.rstrip(), flush=True)
        proc.wait()
    wall = time.time() - start
    client = "cosim_rig_client-" if args.cosim else "pass_controller-"
    ok = os.path.exists(csv) and client in open(log).read() and _finished(csv, args.end_x)
    with lock:
        results[job] = (ok, csv, log, wall)
        print("  pass %s %s in %.0f s wall" % (tag, "done" if ok else "FAILED (see %s)" % log, wall), flush=True)


def cpu_times():
    """(busy, total) jiffies of all cores since boot (/proc/stat), or None where there is none."""
    try:
        with open("/proc/stat") as f:
            v = [int(x) for x in f.readline().split()[1:]]
    except (OSError, ValueError):
        return None
    idle = v[3] + (v[4] if len(v) > 4 else 0)  # idle and waiting for I/O
    return sum(v) - idle, sum(v)


def give_threads(port, n):
    """Asks the pass on this master to run on n threads from now on (node.threads, read once a
    second); its results do not depend on it."""
    try:
        xmlrpc.client.ServerProxy("http://localhost:%d" % port).setParam("/sand_sweep", "/fedem/fedem_sim/node/threads", n)
        return True
    except (OSError, xmlrpc.client.Error):
        return False  # (its master is gone: the pass has just ended)


def report_cost(args, jobs, results, busy):
    """Where the passes' wall time went (their nodes' profiles, added up: DIR/cost_profile.csv), and
    how busy the cores were over the sweep (/proc/stat)."""
    profiles = []
    for j in jobs:
        path = results[j][1] + ".profile.csv"
        try:
            profiles.append(cost_profile.read(path))
        except (OSError, ValueError):
            continue  # (a pass kept from before, or one that did not end cleanly, has none)
    if busy is not None:
        print("sand_sweep: the machine's %d cores were busy %.0f %% of the sweep's time" % (os.cpu_count() or 1, 100.0 * busy))
    if not profiles:
        return
    total = cost_profile.add(profiles)
    cost_profile.write(os.path.join(args.out, "cost_profile.csv"), total)
    print("Where the %d passes' wall time went (their nodes' profiles, added up; parts in wall s):" % len(profiles))
    print("\n".join(cost_profile.table(total)))


def _finished(csv, end_x):
    try:
        _, rows = sand_runs.load_pass(csv)
    except (OSError, ValueError):
        return False
    return bool(rows) and rows[-1]["x_m"] >= end_x - 1e-6


def main():
    share = rospkg.RosPack().get_path("fedem_terramechanics")
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--config", default=os.path.join(share, "config", "sand_bin_small.yaml"))
    ap.add_argument("--slips", default="0,0.1,0.2,0.3,0.4,0.5,0.6")
    ap.add_argument("--urdf", default="", help="the wheel's URDF (default: sand_bin.launch's, urdf/single_wheel_rig.urdf)")
    ap.add_argument("--bed", default="", help="a bed file to use instead of the scene's terrain.dem.bed_file "
                    "(made by make_bed for the same sand and bin; the node refuses one made for other values)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--threads", type=int, default=0, help="OpenMP threads per pass (default cores / jobs)")
    ap.add_argument("--angular-velocity", type=float, default=None, metavar="W",
                    help="the wheel's spin [rad/s] (default: the pass controller's, 5 rad/s)")
    ap.add_argument("--end-x", type=float, default=0.35, help="the pass ends when the wheel centre reaches this x [m]")
    ap.add_argument("--max-time", type=float, default=30.0, help="simulated driving time before a pass counts as stuck [s]")
    ap.add_argument("--out", default=os.path.join(paths.data_dir(), "sand_sweep"))
    ap.add_argument("--port", type=int, default=11411, help="first ROS master port; pass k uses port + k")
    ap.add_argument("--bags", action="store_true", help="record a rosbag of every pass")
    ap.add_argument("--resume", action="store_true", help="after a killed sweep: keep the finished passes, "
                    "continue the others from their checkpoints")
    ap.add_argument("--checkpoint-period", type=float, default=None,
                    help="seconds of wall time between a pass's checkpoints (default: the scene's "
                    "node.checkpoint_period_s; 0: none)")
    ap.add_argument("--region", default="", help="BEHIND,AHEAD: only the sand this far behind and ahead of the "
                    "wheel centre moves (the active-region reduction) [m]")
    ap.add_argument("--region-check", action="store_true", help="run every slip again with the region doubled "
                    "and report how far the answer moved")
    ap.add_argument("--cosim", type=float, default=None, metavar="PERIOD",
                    help="run each pass through the co-simulation interface instead: terrain_node with the "
                    "reference client's rig (scripts/cosim_rig_client.py), exchanging every PERIOD seconds "
                    "(a whole number of the scene's DEM steps)")
    args = ap.parse_args()
    if args.cosim is not None:
        if not 0.0 < args.cosim < float("inf"):
            raise SystemExit("sand_sweep: --cosim needs an exchange period in seconds > 0")
        unsupported = [name for name, given in (("--bags", args.bags), ("--resume", args.resume),
                                                 ("--region", args.region), ("--checkpoint-period",
                                                                             args.checkpoint_period is not None))
                       if given]
        if unsupported:
            raise SystemExit("sand_sweep: --cosim passes have no %s (terrain_node records, checkpoints and "
                             "regions nothing of its own); leave it out" % ", ".join(unsupported))
    args.config = os.path.abspath(args.config)
    args.out = os.path.abspath(args.out)
    try:
        slips = [float(s) for s in args.slips.split(",") if s.strip()]
    except ValueError:
        raise SystemExit("sand_sweep: --slips %r is not a comma-separated list of numbers" % args.slips)
    if args.angular_velocity is not None and not 0.0 < args.angular_velocity < float("inf"):
        raise SystemExit("sand_sweep: --angular-velocity must be a spin in rad/s > 0; got %r" % args.angular_velocity)
    bad = [s for s in slips if not -1.0 < s < 1.0]
    if bad or not slips:
        raise SystemExit("sand_sweep: slips must lie in (-1, 1); got %r" % (bad or slips))
    try:
        args.region = [float(v) for v in args.region.split(",")] if args.region else None
    except ValueError:
        args.region = "bad"
    if args.region == "bad" or (args.region and (len(args.region) != 2 or min(args.region) <= 0)):
        raise SystemExit("sand_sweep: --region needs BEHIND,AHEAD, two positive distances in metres")
    if args.region_check and not args.region:
        raise SystemExit("sand_sweep: --region-check needs --region")
    if args.jobs < 1:
        raise SystemExit("sand_sweep: --jobs must be at least 1")
    if args.checkpoint_period is not None and not 0.0 <= args.checkpoint_period < float("inf"):
        raise SystemExit("sand_sweep: --checkpoint-period must be a number of seconds >= 0")
    if args.bed:
        args.bed = os.path.abspath(args.bed)
        if not os.path.isfile(args.bed):
            raise SystemExit("sand_sweep: --bed %s: no such file" % args.bed)
    bin_x, model = bin_front(args.config)
    if model not in ("dem", "wong_reece"):
        raise SystemExit("sand_sweep: %s has terrain.model %r; the sweep needs soft ground ('dem' or 'wong_reece')"
                         % (args.config, model))
    os.makedirs(args.out, exist_ok=True)
    if os.path.exists(os.path.join(args.out, "sweep.csv")):  # a stale summary would outlive a failed sweep
        os.remove(os.path.join(args.out, "sweep.csv"))
    threads = args.threads or max(1, (os.cpu_count() or 1) // args.jobs)
    print("sand_sweep: %d passes (slips %s) on %s, %d at a time with %d thread(s) each, to x = %.2f m" %
          (len(slips), ",".join("%.2f" % s for s in slips), os.path.basename(args.config), args.jobs, threads,
           args.end_x), flush=True)
    jobs = [(s, 1) for s in slips] + ([(s, 2) for s in slips] if args.region_check else [])
    # Longest first (a pass's simulated time grows as 1 / (1 - s), a doubled region's cost with its
    # size), so that the last pass left running alone is a short one.
    pending = sorted(enumerate(jobs), key=lambda kj: -kj[1][1] / (1.0 - kj[1][0]))
    lock, results, running = threading.Lock(), {}, {}
    start, cpu0 = time.time(), cpu_times()
    cores = os.cpu_count() or 1
    while pending or running:
        running = {t: r for t, r in running.items() if t.is_alive()}
        while pending and len(running) < args.jobs:
            k, job = pending.pop(0)
            t = threading.Thread(target=run_pass, args=(job, args, args.port + k, threads, lock, results))
            t.start()
            running[t] = [args.port + k, threads]
        # Nothing left to start: the passes still running share the cores the others have freed.
        share = max(1, cores // max(1, len(running)))
        for t, r in running.items():
            if not pending and not args.cosim and r[1] < share and give_threads(r[0], share):
                r[1] = share
        time.sleep(0.2)
    # Every pass that left samples is summarised, a stopped one marked so (nothing it measured is lost).
    def summaries_at(scale):
        out = []
        for s in slips:
            ok, csv, _, wall = results[(s, scale)]
            try:
                out.append(sand_runs.summarise(csv, bin_x, complete=ok))
            except (OSError, ValueError):
                continue
            out[-1]["wall_s"] = wall
        return out

    summaries = summaries_at(1)
    if summaries:
        sand_runs.write_summary(os.path.join(args.out, "sweep.csv"), summaries)
        print("Slip sweep on sand (hard: the strip before the bin; sand: centre past the bin front + r):")
        print(sand_runs.table(summaries))
    if args.region_check:
        doubled = {d["slip_cmd"]: d for d in summaries_at(2)}
        print("Active region %g m behind, %g m ahead, against the region doubled (sand part):" % tuple(args.region))
        print("  slip   drawbar pull N: region  doubled  change   sinkage mm: region  doubled  change")
        for a in summaries:
            d = doubled.get(a["slip_cmd"])
            if d is None:
                continue
            dp_change = (a["sand_drawbar_pull_n"] - d["sand_drawbar_pull_n"]) / max(abs(d["sand_drawbar_pull_n"]), 1e-9)
            z_change = (a["sand_sinkage_m"] - d["sand_sinkage_m"]) / max(abs(d["sand_sinkage_m"]), 1e-12)
            print("  %4.2f %22.1f %8.1f %6.1f %% %19.1f %8.1f %6.1f %%" % (
                a["slip_cmd"], a["sand_drawbar_pull_n"], d["sand_drawbar_pull_n"], 100 * dp_change,
                1e3 * a["sand_sinkage_m"], 1e3 * d["sand_sinkage_m"], 100 * z_change))
    failed = [j for j in jobs if not results[j][0]]
    wall, cpu1 = time.time() - start, cpu_times()
    busy = (cpu1[0] - cpu0[0]) / max(cpu1[1] - cpu0[1], 1) if cpu0 and cpu1 else None
    report_cost(args, jobs, results, busy)
    print("sand_sweep: %d of %d passes done in %.0f s wall; outputs in %s" %
          (len(jobs) - len(failed), len(jobs), wall, args.out))
    if failed:
        for j in failed:
            print("sand_sweep: pass s=%.2f (region x%g) failed; log %s, its last lines:" % (j[0], j[1], results[j][2]),
                  file=sys.stderr)
            try:
                tail = open(results[j][2], errors="replace").read().splitlines()[-12:]
            except OSError:
                tail = []
            for line in tail:
                print("    " + re.sub(r"\x1b\[[0-9;]*m|\x1b\]2;[^\x07]*\x07", "", line), file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
