#!/usr/bin/env python3
"""The node's contract on hard terrain, through its topics and services."""
import math
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from fedem_terramechanics.msg import WheelState
from fedem_terramechanics.srv import SaveState
from geometry_msgs.msg import WrenchStamped
from rosgraph_msgs.msg import Clock
from sensor_msgs import point_cloud2
from sensor_msgs.msg import JointState, PointCloud2
from std_msgs.msg import Float64
from std_srvs.srv import Empty

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ros_test_util import wait_for  # noqa: E402

LOAD = 1295.0
R = 0.16
MU = 0.3  # wheel-hard terrain friction, config/hard_terrain.yaml


class HardTerrain(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.states, self.clocks, self.diags = [], [], []
        self.last = {}
        rospy.Subscriber("/clock", Clock, lambda m: self.clocks.append(m.clock.to_sec()))
        rospy.Subscriber("wheel_state", WheelState, self.on_state)
        self.wrenches = []
        rospy.Subscriber("wheel_wrench", WrenchStamped, self.on_wrench)
        rospy.Subscriber("joint_states", JointState, lambda m: self.last.__setitem__("joint", m))
        rospy.Subscriber("/diagnostics", DiagnosticArray, lambda m: self.diags.append(m))
        self.w_pub = rospy.Publisher("cmd_angular_velocity", Float64, queue_size=1)
        self.v_pub = rospy.Publisher("cmd_linear_velocity", Float64, queue_size=1)

    def on_wrench(self, m):
        with self.lock:
            self.wrenches.append(m)
            self.last["wrench"] = m

    def wrenches_after(self, t0):
        with self.lock:
            return [w for w in self.wrenches if w.header.stamp.to_sec() >= t0]

    def on_state(self, m):
        with self.lock:
            self.states.append(m)

    def latest(self):
        with self.lock:
            return self.states[-1] if self.states else None

    def states_after(self, t0):
        with self.lock:
            return [s for s in self.states if s.header.stamp.to_sec() >= t0]

    def command(self, w, v):
        self.w_pub.publish(Float64(w))
        self.v_pub.publish(Float64(v))

    def diag_value(self, key):
        if not self.diags:
            return None
        for kv in self.diags[-1].status[0].values:
            if kv.key == key:
                return kv.value

    def test_contract(self):
        wait_for(lambda: self.latest() is not None and self.latest().phase == "driving", 60, "the driving phase")
        t0 = self.latest().header.stamp.to_sec() + 0.1
        wait_for(lambda: self.latest().header.stamp.to_sec() > t0 + 0.2, 30, "0.2 s at rest")
        rest = [s.normal_force for s in self.states_after(t0)]
        p = sum(rest) / len(rest)
        self.assertLess(abs(p - LOAD), 0.01 * LOAD, "at rest P = %.1f N, load %.1f N" % (p, LOAD))
        self.assertGreater(self.latest().sinkage, 0.0)
        self.assertEqual(self.last["wrench"].header.frame_id, "wheel_hub")
        self.assertEqual(self.last["joint"].name, ["wheel_joint"])

        # Drive at 30 % slip: the drawbar pull is positive (friction-limited on hard ground).
        w, s = 5.0, 0.3
        v = (1 - s) * R * w
        wait_for(lambda: self.w_pub.get_num_connections() > 0 and self.v_pub.get_num_connections() > 0, 10,
                 "command subscribers")
        self.command(w, v)
        wait_for(lambda: abs(self.latest().slip - s) < 1e-9, 30, "the commanded slip")
        t1 = self.latest().header.stamp.to_sec() + 0.1
        wait_for(lambda: self.latest().header.stamp.to_sec() > t1 + 0.2, 30, "0.2 s of driving")
        driven = self.states_after(t1)
        dp = sum(x.drawbar_pull for x in driven) / len(driven)
        self.assertGreater(dp, 0.0)
        self.assertLess(abs(dp - 0.3 * LOAD), 0.05 * 0.3 * LOAD, "N = %.1f N, mu P = %.1f N" % (dp, 0.3 * LOAD))
        # The wrench in the hub frame (x along travel, z up, not turning with the wheel), averaged over
        # the same stretch: force.z is the load, force.x / force.z the friction coefficient (Coulomb
        # limit at 30 % slip on hard ground), force.x the drawbar pull of wheel_state.
        ws = self.wrenches_after(t1)
        self.assertGreater(len(ws), 10)
        fx = sum(w.wrench.force.x for w in ws) / len(ws)
        fz = sum(w.wrench.force.z for w in ws) / len(ws)
        self.assertLess(abs(fz - LOAD), 0.01 * LOAD, "hub force.z %.1f N, load %.1f N" % (fz, LOAD))
        self.assertLess(abs(fx / fz - MU), 0.02 * MU, "hub force.x / force.z %.4f, mu %.2f" % (fx / fz, MU))
        self.assertLess(abs(fx - dp), 0.02 * abs(dp), "hub force.x %.1f N, drawbar pull %.1f N" % (fx, dp))

        # A NaN command is rejected; the last good one holds and /diagnostics counts it.
        self.w_pub.publish(Float64(float("nan")))
        wait_for(lambda: (self.diag_value("rejected_commands") or "0") != "0", 30, "the rejection in /diagnostics")
        wait_for(lambda: self.latest().header.stamp.to_sec() > t1 + 0.5, 30, "more driving")
        self.assertEqual(self.latest().angular_velocity, w)
        self.assertTrue(math.isfinite(self.latest().drawbar_pull))

        # /clock never ran backwards.
        c = list(self.clocks)
        self.assertGreater(len(c), 10)
        self.assertTrue(all(b >= a for a, b in zip(c, c[1:])), "clock went backwards")

        # The cloud is built on demand and has the documented fields.
        clouds = []
        rospy.Subscriber("terrain_cloud", PointCloud2, clouds.append)
        wait_for(lambda: clouds, 30, "a terrain cloud")
        self.assertEqual([f.name for f in clouds[0].fields], ["x", "y", "z", "radius", "vx", "vy", "vz", "id"])
        self.assertGreater(clouds[0].width, 0)
        # ... and holds only the terrain from 2 m behind to 3 m ahead of the wheel (node/cloud_behind_m,
        # cloud_ahead_m in the launch file) of a 200 m strip.
        xs = [p[0] for p in point_cloud2.read_points(clouds[-1], field_names=("x",))]
        wheel_x = self.latest().wheel_position.x
        self.assertGreater(len(xs), 0)
        self.assertGreaterEqual(min(xs), wheel_x - 2.0 - 0.5)
        self.assertLessEqual(max(xs), wheel_x + 3.0 + 0.5)
        # (The points are the 1 m cells' centres: the window holds at least 4 of them, 3 m apart, however
        # far the wheel has got - it starts 0.5 m from the strip's start, so the window may be cut there.
        # More than 3 m is not asserted: on a loaded machine the wheel may not have driven that far.)
        self.assertGreaterEqual(max(xs) - min(xs), 2.99)

        # Services: pause holds simulated time, unpause resumes, save_state writes, reset restarts.
        rospy.wait_for_service("fedem_sim/pause", 10)
        rospy.ServiceProxy("fedem_sim/pause", Empty)()
        time.sleep(0.2)  # let an in-flight chunk finish
        n = len(self.clocks)
        t_paused = self.clocks[-1]
        wait_for(lambda: True, 1, "")
        time.sleep(0.5)
        self.assertEqual(self.clocks[-1], t_paused, "time advanced while paused")
        self.assertLessEqual(len(self.clocks) - n, 1)
        res = rospy.ServiceProxy("fedem_sim/save_state", SaveState)("")
        self.assertTrue(res.success, res.message)
        self.assertTrue(os.path.exists(os.path.join(os.environ["ROS_HOME"], "fedem_terramechanics",
                                                    "hard_terrain_state.bin")))
        bad = rospy.ServiceProxy("fedem_sim/save_state", SaveState)("/nonexistent_dir/x.bin")
        self.assertFalse(bad.success)
        self.assertIn("cannot write", bad.message)
        rospy.ServiceProxy("fedem_sim/unpause", Empty)()
        wait_for(lambda: self.clocks[-1] > t_paused + 0.05, 30, "time to advance after unpause")
        with self.lock:
            before = len(self.states)
        rospy.ServiceProxy("fedem_sim/reset", Empty)()

        def lowered_again():
            with self.lock:
                return any(m.phase == "lowering" for m in self.states[before:])
        wait_for(lowered_again, 30, "the lowering phase after reset")


if __name__ == "__main__":
    rospy.init_node("test_hard_terrain")
    rostest.rosrun("fedem_terramechanics", "hard_terrain", HardTerrain)
