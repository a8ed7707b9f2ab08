#!/usr/bin/env python3
"""Soak: the simulator on the sand for a long time under load, its memory and speed watched.

  soak.py [--minutes 60] [--config SCENE.yaml] [--out DIR] [--port 11581] [--threads N]

Runs sim.launch free-running, as fast as the machine allows, on the scene (default the small sand bin,
its bed made by make_bed if missing) with the wheel in the sand. The first tenth of the time is the
baseline: commands at 10 Hz, nobody on the cloud. Then the load: WheelCommands at 1 kHz of wall time
(the wheel driven back and forth about where it started, so that it stays in the bin for any length
of run) and the terrain cloud subscribed at 50 Hz of simulated time. Every 10 s it samples the
simulator's resident memory (/proc/PID/status), its simulated time and steps per second
(/diagnostics), the commands sent and the clouds received, into DIR/soak.csv, and at the end draws
DIR/soak.png and prints: the memory at the start of the load and at the end (and its growth per
hour, fitted over the load's second half), the real-time factor of the baseline and of the load, and whether the
simulator ran to the end. Exit 0 when it did, 1 otherwise. Not a test: it reports, it asserts nothing
about speed. Needs the ROS environment (scripts/setup.sh).
"""
import argparse
import csv
import math
import os
import subprocess
import sys
import tempfile
import threading
import time

import rospkg
import yaml

from fedem_terramechanics import paths  # noqa: E402


def rss_mb(pid):
    with open("/proc/%d/status" % pid) as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    return math.nan


def make_scene(config, out):
    with open(config) as f:
        scene = yaml.safe_load(f)
    dem = scene["terrain"]["dem"]
    bin_lo, bin_hi = dem["bin_lo_m"], dem["bin_hi_m"]
    scene.setdefault("rig", {})["initial_x_m"] = 0.5 * (bin_lo[0] + bin_hi[0])
    node = scene.setdefault("node", {})
    node.update({"cloud_rate_hz": 50.0, "publish_rate_hz": 100.0, "checkpoint_period_s": 0.0})
    path = os.path.join(out, "soak_scene.yaml")
    with open(path, "w") as f:
        yaml.safe_dump(scene, f)
    return path, bin_hi[0] - bin_lo[0]


class Load:
    """The commands and the cloud subscriber, and what they count."""

    def __init__(self, rospy, radius):
        from fedem_terramechanics.msg import WheelCommand
        from diagnostic_msgs.msg import DiagnosticArray
        self.rospy, self.WheelCommand, self.radius = rospy, WheelCommand, radius
        self.sent = self.clouds = 0
        self.rate_hz = 10.0
        self.sim_time = self.steps_per_s = self.rtf = math.nan
        self.pub = rospy.Publisher("/fedem/cmd", WheelCommand, queue_size=1000)
        rospy.Subscriber("/diagnostics", DiagnosticArray, self.on_diag, queue_size=10)
        self.cloud_sub = None
        self.stop = False

    def on_diag(self, msg):
        for st in msg.status:
            if "fedem_sim" in st.name:
                v = {kv.key: kv.value for kv in st.values}
                self.sim_time = float(v.get("sim_time_s", "nan"))
                self.steps_per_s = float(v.get("steps_per_second", "nan"))
                self.rtf = float(v.get("real_time_factor", "nan"))

    def on_cloud(self, msg):
        self.clouds += 1

    def subscribe_cloud(self):
        from sensor_msgs.msg import PointCloud2
        self.cloud_sub = self.rospy.Subscriber("/fedem/terrain_cloud", PointCloud2, self.on_cloud,
                                               queue_size=2, buff_size=2 ** 24)

    def run(self):
        start = due = time.time()
        while not self.stop:
            t = time.time() - start
            w = 2.0 * math.sin(2.0 * math.pi * t / 40.0)  # back and forth: 40 s of wall time a cycle
            msg = self.WheelCommand()
            msg.angular_velocity, msg.linear_velocity = w, 0.7 * self.radius * w
            self.pub.publish(msg)
            self.sent += 1
            due += 1.0 / self.rate_hz
            time.sleep(max(0.0, due - time.time()))


def main():
    share = rospkg.RosPack().get_path("fedem_terramechanics")
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--minutes", type=float, default=60.0)
    ap.add_argument("--config", default=os.path.join(share, "config", "sand_bin_small.yaml"))
    ap.add_argument("--out", default=os.path.join(paths.data_dir(), "soak"))
    ap.add_argument("--port", type=int, default=11581)
    ap.add_argument("--threads", type=int, default=0, help="OpenMP threads of the simulator (default all)")
    args = ap.parse_args()
    if not args.minutes > 0:
        raise SystemExit("soak: --minutes must be positive")
    os.makedirs(args.out, exist_ok=True)
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % args.port)
    if args.threads:
        env["OMP_NUM_THREADS"] = str(args.threads)
    make_bed = subprocess.run(["catkin_find", "--first-only", "--libexec", "fedem_terramechanics", "make_bed"],
                              capture_output=True, text=True).stdout.strip()
    subprocess.run([make_bed, "--config", args.config], check=True, env=env)
    scene, _ = make_scene(args.config, args.out)
    log = open(os.path.join(args.out, "soak_roslaunch.log"), "w")
    launch = subprocess.Popen(["roslaunch", "-p", str(args.port), "fedem_terramechanics", "sim.launch",
                               "config:=" + scene, "real_time_factor:=0"], stdout=log, stderr=subprocess.STDOUT,
                              env=env)
    os.environ["ROS_MASTER_URI"] = env["ROS_MASTER_URI"]
    import rosgraph
    import rospy
    import xmlrpc.client
    master = rosgraph.Master("/soak")
    deadline = time.time() + 120
    pid = None
    while time.time() < deadline and pid is None and launch.poll() is None:
        try:
            uri = master.lookupNode("/fedem/fedem_sim")
            pid = xmlrpc.client.ServerProxy(uri).getPid("/soak")[2]
        except Exception:  # not up yet
            time.sleep(0.5)
    if pid is None:
        launch.terminate()
        raise SystemExit("soak: the simulator did not come up; see %s" % log.name)
    rospy.init_node("soak", anonymous=True, disable_signals=True)
    radius = float(rospy.get_param("/fedem/fedem_sim/loaded/wheel_radius_m", 0.1))
    load = Load(rospy, radius)
    threading.Thread(target=load.run, daemon=True).start()
    total, baseline = 60.0 * args.minutes, 6.0 * args.minutes
    rows, start, loaded = [], time.time(), False
    print("soak: %.0f min on %s (baseline %.0f s, then 1 kHz commands and the cloud); samples in %s" %
          (args.minutes, os.path.basename(args.config), baseline, args.out), flush=True)
    while time.time() - start < total and launch.poll() is None:
        time.sleep(10.0)
        wall = time.time() - start
        if not loaded and wall >= baseline:
            loaded, load.rate_hz = True, 1e3
            load.subscribe_cloud()
        try:
            mem = rss_mb(pid)
        except OSError:
            break
        rows.append({"wall_s": round(wall, 1), "phase": "load" if loaded else "baseline", "rss_mb": round(mem, 2),
                     "sim_time_s": load.sim_time, "steps_per_s": load.steps_per_s, "real_time_factor": load.rtf,
                     "commands_sent": load.sent, "clouds_received": load.clouds})
        print("  %6.0f s  %-8s rss %7.1f MB  sim %7.3f s  %6.0f steps/s  commands %8d  clouds %6d" % (
            wall, rows[-1]["phase"], mem, load.sim_time, load.steps_per_s, load.sent, load.clouds), flush=True)
    survived = launch.poll() is None
    load.stop = True
    launch.terminate()
    launch.wait(timeout=60)
    report(args.out, rows, survived)
    sys.exit(0 if survived else 1)


def report(out, rows, survived):
    path = os.path.join(out, "soak.csv")
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]) if rows else ["wall_s"])
        w.writeheader()
        w.writerows(rows)
    base = [r for r in rows if r["phase"] == "baseline"]
    load = [r for r in rows if r["phase"] == "load"]

    def rtf(rs):
        if len(rs) < 2:
            return math.nan
        return (rs[-1]["sim_time_s"] - rs[0]["sim_time_s"]) / (rs[-1]["wall_s"] - rs[0]["wall_s"])

    growth = math.nan
    late = load[len(load) // 2:]  # (the second half: after the buffers of the load have been made)
    if len(late) >= 3:
        xs, ys = [r["wall_s"] for r in late], [r["rss_mb"] for r in late]
        mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
        growth = 3600.0 * sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
    print("soak: %s; resident memory %.1f MB at the start of the load, %.1f MB at the end (%+.2f MB per hour "
          "fitted over the second half of the load); real-time factor %.4f in the baseline, %.4f under the load; %s" % (
              "the simulator ran to the end" if survived else "THE SIMULATOR STOPPED",
              load[0]["rss_mb"] if load else math.nan, load[-1]["rss_mb"] if load else math.nan, growth,
              rtf(base), rtf(load), path))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, (a, b) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    t = [r["wall_s"] / 60.0 for r in rows]
    a.plot(t, [r["rss_mb"] for r in rows])
    a.set_ylabel("resident memory [MB]")
    b.plot(t, [r["steps_per_s"] for r in rows])
    b.set_ylabel("steps per second")
    b.set_xlabel("wall time [min]")
    for ax in (a, b):
        if base and load:
            ax.axvline(load[0]["wall_s"] / 60.0, color="grey", lw=0.8)
    a.set_title("soak: baseline, then 1 kHz commands and the cloud at 50 Hz")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "soak.png"), dpi=100)


if __name__ == "__main__":
    main()
