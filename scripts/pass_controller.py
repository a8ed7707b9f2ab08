#!/usr/bin/env python3
"""Controller for one pass of the seed's experiment (its Fig. 3, step 3) at one slip.

Once the simulator reports the wheel driving (it has settled on the hard terrain under its load), it
commands w = ~angular_velocity and v = (1 - ~slip) r w, so the wheel travels from the hard terrain into
the sand. Every WheelState from then on (the node's publish rate; ~sample_period_s thins them) becomes a
row of ~csv: time, wheel position, P, N, G, R, driving torque, sinkage, slip. With ~clouds (default on
when ~csv is set) it also keeps the first and the last terrain_cloud it receives and writes them beside
the CSV as <csv>.cloud_start.csv and <csv>.cloud_end.csv (id, x, y, z, vx, vy, vz, radius: the bed
before and after the pass, for the seed's Figs. 11-12). A progress line is printed
every tenth of the way. The pass ends when the wheel centre reaches ~end_x_m (exit 0), or fails when
~max_time_s of simulated driving pass first (exit 1: the wheel is stuck). The rows are also kept as
they are made in <csv>.partial (fedem_terramechanics.pass_journal): with ~resume, a pass whose
simulator resumes from its checkpoint (node.resume) goes on from them, and its CSV is the one an
uninterrupted pass writes. It answers each WheelState
that scripts/lock_step_gate.py admits with a WheelCommand, so it drives a lock-step simulator one
control period at a time, the same periods on every run (a waiting simulator publishes its last state
again, which is what starts the exchange). The particles the simulator's guards removed (its /diagnostics `removed_particles`, as of the last report it received) go
into the CSV's header line and the last progress line.
"""
import math
import os
import sys
import time

import rospy
from fedem_terramechanics.msg import WheelCommand, WheelState
from diagnostic_msgs.msg import DiagnosticArray
from sensor_msgs.msg import PointCloud2

from fedem_terramechanics import rig_params, sand_runs  # noqa: E402
from fedem_terramechanics.lock_step_gate import StateGate  # noqa: E402
from fedem_terramechanics.pass_journal import JournalError, PassJournal  # noqa: E402

COLUMNS = sand_runs.PASS_COLUMNS


class Pass:
    def __init__(self):
        self.slip = float(rospy.get_param("~slip", 0.3))
        self.w = float(rospy.get_param("~angular_velocity", 5.0))
        self.end_x = float(rospy.get_param("~end_x_m", 0.4))
        self.max_time = float(rospy.get_param("~max_time_s", 30.0))
        self.period = float(rospy.get_param("~sample_period_s", 0.0))
        self.csv = rospy.get_param("~csv", "")
        resume = bool(rospy.get_param("~resume", False))
        self.radius = float(rospy.get_param("~wheel_radius", 0.0)) or rig_params.wheel_radius_from_urdf()
        problems = []
        if not (math.isfinite(self.slip) and -1.0 < self.slip < 1.0):
            problems.append("~slip %r is not in (-1, 1)" % self.slip)
        if not (math.isfinite(self.w) and self.w > 0.0):
            problems.append("~angular_velocity %r must be a positive number" % self.w)
        if not (math.isfinite(self.max_time) and self.max_time > 0.0):
            problems.append("~max_time_s %r must be positive" % self.max_time)
        if not math.isfinite(self.end_x):
            problems.append("~end_x_m %r is not a number" % self.end_x)
        if not self.radius > 0.0:
            problems.append("cannot find the wheel radius in robot_description; set ~wheel_radius")
        if problems:
            for p in problems:
                rospy.logfatal("pass_controller: %s", p)
            sys.exit(1)
        self.v = (1.0 - self.slip) * self.radius * self.w
        self.rows = []  # as CSV text
        self.journal = None
        if self.csv:
            try:
                self.journal = PassJournal(self.csv + ".partial", COLUMNS, resume)
            except (JournalError, OSError) as e:
                rospy.logfatal("pass_controller: %s", e)
                sys.exit(1)
            self.rows = self.journal.lines
        self.start_t = None
        self.start_x = None
        self.last_sample = -math.inf
        self.next_report = 0.1
        self.result = None  # 0 done, 1 stuck
        self.last_state_wall = time.time()
        self.rows_checked = False
        self.pub = rospy.Publisher("cmd", WheelCommand, queue_size=10)
        self.gate = StateGate(self.pub, warn=rospy.logwarn)
        self.sub = rospy.Subscriber("wheel_state", WheelState, self.on_state, queue_size=100)
        self.removed = 0  # particles the simulator's guards removed, from /diagnostics
        self.diag_sub = rospy.Subscriber("/diagnostics", DiagnosticArray, self.on_diagnostics, queue_size=10)
        self.clouds = [None, None]  # first and last terrain cloud
        # A resumed pass keeps the first cloud of the pass it continues (written when it came).
        self.have_start_cloud = bool(self.journal and self.journal.resumed and
                                     os.path.exists(self.cloud_path("cloud_start")))
        if bool(rospy.get_param("~clouds", bool(self.csv))):
            self.cloud_sub = rospy.Subscriber("terrain_cloud", PointCloud2, self.on_cloud, queue_size=2)

    def on_diagnostics(self, msg):
        for status in msg.status:
            if "fedem_sim: " in status.name:
                for kv in status.values:
                    if kv.key == "removed_particles":
                        self.removed = max(self.removed, int(kv.value))

    def cloud_path(self, name):
        return "%s.%s.csv" % (self.csv, name)

    def on_cloud(self, msg):
        if self.result is not None:
            return
        if self.clouds[0] is None and not self.have_start_cloud:
            self.clouds[0] = msg
            self.write_cloud("cloud_start", msg)
        else:
            self.clouds[1] = msg

    def command(self, stamp):
        msg = WheelCommand()
        msg.header.stamp = stamp
        if self.start_t is not None:
            msg.angular_velocity, msg.linear_velocity = self.w, self.v
        self.pub.publish(msg)

    def resume_from_journal(self, t, st):
        """The first state of a resumed simulator: the journal's rows before it stand, as do the start
        of the drive and the progress they imply."""
        try:
            self.journal.resume_at(t, st.phase == "driving")
        except JournalError as e:
            rospy.logfatal("pass_controller: %s", e)
            self.result = 1
            return
        self.rows = self.journal.lines
        if self.rows:
            first, last = self.rows[0].split(","), self.rows[-1].split(",")
            self.start_t, self.start_x = float(first[0]), float(first[1])
            self.last_sample = float(last[0])
            span = self.end_x - self.start_x
            frac = (float(last[1]) - self.start_x) / span if span > 0 else 1.0
            self.next_report = math.floor(frac * 10 + 1e-9) / 10 + 0.1
            rospy.loginfo("pass_controller: resumed at t = %.4f s with %d rows of the pass", t, len(self.rows))

    def on_state(self, st):
        self.last_state_wall = time.time()
        if self.result is not None or not self.gate.admit(st):
            return
        t, x = st.header.stamp.to_sec(), st.wheel_position.x
        if self.journal and self.journal.resumed and not self.rows_checked:
            self.rows_checked = True
            self.resume_from_journal(t, st)
            if self.result is not None:
                return
        if st.phase == "driving" and self.start_t is None:
            self.start_t, self.start_x = t, x
            rospy.loginfo("pass_controller: driving from x = %.3f m at slip %.2f (w %.2f rad/s, v %.3f m/s)",
                          x, self.slip, self.w, self.v)
        if self.start_t is not None:
            if t - self.last_sample >= self.period - 1e-9:
                self.last_sample = t
                row = ",".join(str(v) for v in (
                    t, x, st.wheel_position.z, st.phase, st.slip, st.angular_velocity, st.linear_velocity,
                    st.normal_force, st.drawbar_pull, st.gross_traction, st.resistance, st.driving_torque,
                    st.sinkage, st.contact_count))
                if self.journal:
                    self.journal.append(row)  # (the journal's list is self.rows)
                else:
                    self.rows.append(row)
            span = self.end_x - self.start_x
            frac = (x - self.start_x) / span if span > 0 else 1.0
            if frac >= self.next_report:
                print("pass s=%.2f: %3.0f %% x %.3f m  t %.2f s  P %.0f N  N %.0f N  sinkage %.1f mm%s" %
                      (self.slip, 100 * min(frac, 1.0), x, t, st.normal_force, st.drawbar_pull, 1e3 * st.sinkage,
                       "  removed %d" % self.removed if self.removed else ""), flush=True)
                self.next_report = math.floor(frac * 10 + 1e-9) / 10 + 0.1
            if x >= self.end_x:
                self.result = 0
            elif t - self.start_t > self.max_time:
                rospy.logerr("pass_controller: the wheel is stuck: x = %.3f m after %.1f s of driving (end %.3f m)",
                             x, t - self.start_t, self.end_x)
                self.result = 1
        if self.result is None:
            self.command(st.header.stamp)

    def write(self):
        """The CSV, whole; the journal goes once the pass has ended (a pass stopped short keeps it, to
        be resumed)."""
        if not self.csv:
            return
        tmp = self.csv + ".tmp"
        with open(tmp, "w") as f:
            f.write("# slip_cmd=%r angular_velocity_cmd=%r linear_velocity_cmd=%r wheel_radius=%r "
                    "removed_particles=%d\n" % (self.slip, self.w, self.v, self.radius, self.removed))
            f.write(COLUMNS + "\n")
            for r in self.rows:
                f.write(r + "\n")
        os.replace(tmp, self.csv)
        if self.clouds[1] is not None:
            self.write_cloud("cloud_end", self.clouds[1])
        if self.result is not None and self.journal:
            self.journal.remove()

    def write_cloud(self, name, msg):
        from sensor_msgs import point_cloud2
        path = self.cloud_path(name)
        with open(path + ".tmp", "w") as f:
            f.write("# stamp=%r\nid,x,y,z,vx,vy,vz,radius\n" % msg.header.stamp.to_sec())
            for x, y, z, r, vx, vy, vz, i in point_cloud2.read_points(
                    msg, field_names=("x", "y", "z", "radius", "vx", "vy", "vz", "id")):
                if r > 0.0:  # particles, not surface vertices
                    f.write("%d,%.6g,%.6g,%.6g,%.5g,%.5g,%.5g,%.5g\n" % (i, x, y, z, vx, vy, vz, r))
        os.replace(path + ".tmp", path)


def main():
    rospy.init_node("pass_controller")
    run = Pass()
    while not rospy.is_shutdown() and run.result is None:
        time.sleep(0.05)
    run.write()
    sys.exit(run.result if run.result is not None else 1)


if __name__ == "__main__":
    main()
