#!/usr/bin/env python3
"""Example controller: a slip sweep on the single-wheel rig.

For each slip s in ~slips it commands the wheel spin w (~angular_velocity) and the carriage speed
v = (1 - s) r w for ~segment_time seconds of simulated time, averages the drawbar pull, vertical
force and sinkage over the second half of each segment, prints a table and (if ~csv is set) writes
it as CSV. It answers every WheelState with a WheelCommand, so it drives a lock-step simulator one
control period at a time and a free-running one at its publish rate. It exits when the sweep is done.
"""
import math
import sys
import time

import rospy
from fedem_terramechanics.msg import WheelCommand, WheelState

from fedem_terramechanics import rig_params  # noqa: E402
from fedem_terramechanics.lock_step_gate import StateGate  # noqa: E402


class SlipSweep:
    def __init__(self):
        self.slips = [float(s) for s in rospy.get_param("~slips", [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6])]
        self.w = float(rospy.get_param("~angular_velocity", 5.0))
        self.segment = float(rospy.get_param("~segment_time", 1.0))
        self.csv = rospy.get_param("~csv", "")
        self.radius = self._wheel_radius()
        for s in self.slips:
            if not (math.isfinite(s) and -1.0 < s <= 1.0):
                rospy.logfatal("slip_sweep: slip %r not in (-1, 1]", s)
                sys.exit(1)
        self.index = -1
        self.segment_start = None
        self.samples = []
        self.rows = []
        self.done = False
        self.pub = rospy.Publisher("cmd", WheelCommand, queue_size=10)
        self.sub = rospy.Subscriber("wheel_state", WheelState, self.on_state, queue_size=100)
        self.gate = StateGate(self.pub, warn=rospy.logwarn)

    def _wheel_radius(self):
        r = rospy.get_param("~wheel_radius", 0.0)
        if r > 0:
            return float(r)
        r = rig_params.wheel_radius_from_urdf()
        if r > 0:
            return r
        rospy.logfatal("slip_sweep: cannot find the wheel radius; set ~wheel_radius")
        sys.exit(1)

    def command(self, stamp):
        msg = WheelCommand()
        msg.header.stamp = stamp
        if 0 <= self.index < len(self.slips):
            msg.angular_velocity = self.w
            msg.linear_velocity = (1.0 - self.slips[self.index]) * self.radius * self.w
        self.pub.publish(msg)

    def on_state(self, st):
        if not self.gate.admit(st):
            return
        t = st.header.stamp.to_sec()
        if st.phase == "driving" and not self.done:
            if self.index < 0:
                self.index, self.segment_start, self.samples = 0, t, []
            elif t - self.segment_start >= self.segment - 1e-9:
                self.finish_segment()
                self.index += 1
                self.segment_start, self.samples = t, []
                if self.index >= len(self.slips):
                    self.done = True
            elif t - self.segment_start >= 0.5 * self.segment:
                self.samples.append((st.slip, st.drawbar_pull, st.normal_force, st.sinkage, st.driving_torque))
        if not self.done:
            self.command(st.header.stamp)

    def finish_segment(self):
        n = len(self.samples)
        if n == 0:
            return
        mean = [sum(c) / n for c in zip(*self.samples)]
        sd_dp = math.sqrt(sum((s[1] - mean[1]) ** 2 for s in self.samples) / n)
        self.rows.append((self.slips[self.index], mean[0], mean[1], sd_dp, mean[2], mean[3], mean[4], n))

    def report(self):
        head = "slip_cmd  slip  drawbar_pull_N  sd_N  normal_force_N  sinkage_mm  torque_Nm  samples"
        lines = [head]
        for r in self.rows:
            lines.append("%8.2f %5.3f %15.1f %5.1f %15.1f %11.3f %10.2f %8d" %
                         (r[0], r[1], r[2], r[3], r[4], r[5] * 1e3, r[6], r[7]))
        print("\n".join(lines), flush=True)
        if self.csv:
            with open(self.csv, "w") as f:
                f.write("slip_cmd,slip,drawbar_pull_n,drawbar_pull_sd_n,normal_force_n,sinkage_m,torque_nm,samples\n")
                for r in self.rows:
                    f.write(",".join(str(x) for x in r) + "\n")


def main():
    rospy.init_node("slip_sweep")
    sweep = SlipSweep()
    # Every state is answered once (a lock-step simulator repeats its state while it waits).
    while not rospy.is_shutdown() and not sweep.done:
        time.sleep(0.05)
    if sweep.done:
        sweep.report()


if __name__ == "__main__":
    main()
