#!/usr/bin/env python3
"""The rover node on hard ground, in lock-step: at rest its wheels carry its weight split front/rear as
its centre of mass says; driven straight through the skid-steer mixer it does not yaw, its odometry
is its motion integrated, its joint states spin at the commanded rate; two rovers fed the same
commands publish the same states bit for bit; commands that cannot be applied are rejected."""
import math
import threading
import unittest

import rospy
import rostest
from fedem_terramechanics.msg import RoverCommand, RoverState
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState

import os
import sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ros_test_util import wait_for  # noqa: E402

MASS, G = 40.0, 9.81
FRONT = (28.0 * 0.04 / 40.0 + 0.25) / 0.5  # statics of the URDF's centre of mass: the front axle's share


def stamp_at(t):
    """The stamp of simulated time t, to the nanosecond (rospy's from_sec truncates)."""
    ns = int(round(t * 1e9))
    return rospy.Time(ns // 1000000000, ns % 1000000000)


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class Rover(unittest.TestCase):
    def test_lock_step_rovers(self):
        lock = threading.Lock()
        got = {ns: {"state": {}, "odom": {}, "joints": {}} for ns in "ab"}

        def keep(ns, kind):
            def f(m):
                with lock:
                    got[ns][kind][m.header.stamp] = m
            return f

        subs = []
        for ns in "ab":
            subs.append(rospy.Subscriber("/%s/rover_state" % ns, RoverState, keep(ns, "state"), queue_size=100))
            subs.append(rospy.Subscriber("/%s/odom" % ns, Odometry, keep(ns, "odom"), queue_size=100))
            subs.append(rospy.Subscriber("/%s/joint_states" % ns, JointState, keep(ns, "joints"), queue_size=100))
        pubs = {ns: rospy.Publisher("/%s/cmd" % ns, RoverCommand, queue_size=100) for ns in "ab"}
        wait_for(lambda: all(p.get_num_connections() > 0 for p in pubs.values()) and
                 all(s.get_num_connections() > 0 for s in subs), 30, "connections")
        period = 0.01
        radius = rospy.get_param("/a/fedem_rover/loaded/wheel_radius_m")
        self.assertAlmostEqual(rospy.get_param("/a/fedem_rover/loaded/track_m"), 0.5, places=9)

        def run(first, last, v):
            for k in range(first, last):
                cmd = RoverCommand()
                cmd.twist.linear.x = v
                for p in pubs.values():
                    p.publish(cmd)
                stamp = stamp_at((k + 1) * period)
                wait_for(lambda: all(stamp in got[ns][kind] for ns in "ab" for kind in ("state", "odom")), 30,
                         "the states at step %d" % k, poll=0.0005)

        run(0, 100, 0.0)  # 1 s at rest
        with lock:
            rest = [got["a"]["state"][t] for t in sorted(got["a"]["state"]) if t.to_sec() > 0.5 + 1e-9]
        fz = [sum(s.wrenches[k].force.z for s in rest) / len(rest) for k in range(4)]
        self.assertAlmostEqual(sum(fz), MASS * G, delta=0.01 * MASS * G)
        self.assertAlmostEqual((fz[0] + fz[1]) / sum(fz), FRONT, delta=0.02 * FRONT)
        v = 0.3
        run(100, 300, v)  # 2 s driving straight
        with lock:
            odoms = [got["a"]["odom"][t] for t in sorted(got["a"]["odom"])]
            joints = got["a"]["joints"][max(got["a"]["joints"])]
            a = dict(got["a"]["state"])
            b = dict(got["b"]["state"])
        last = odoms[-1]
        # No yaw but rounding's: the mirror-image wheels' dynamics round apart by 1e-18, which a probe's
        # contact spring moving to the strip's next triangle a step earlier on one side turns into a
        # kick of a few 1e-6 rad (docs/rover.md); a drive or mixer that favoured a side gives 1e-3 and more.
        self.assertLess(abs(yaw_of(last.pose.pose.orientation)), 1e-5)
        self.assertLess(abs(last.pose.pose.position.y), 1e-5)
        self.assertAlmostEqual(last.twist.twist.linear.x, v, delta=0.03 * v)
        # The odometry's pose is its twist integrated (trapezoids over the 10 ms samples, within 1 %).
        moved = sum(0.5 * (p.twist.twist.linear.x + q.twist.twist.linear.x) * (q.header.stamp - p.header.stamp).to_sec()
                    for p, q in zip(odoms, odoms[1:]))
        self.assertAlmostEqual(last.pose.pose.position.x - odoms[0].pose.pose.position.x, moved, delta=0.01 * moved)
        for w in joints.velocity:
            self.assertAlmostEqual(w, v / radius, places=9)
        self.assertEqual(joints.name, ["wheel_fl_joint", "wheel_fr_joint", "wheel_rl_joint", "wheel_rr_joint"])
        self.assertEqual(last.child_frame_id, "a/base_link")
        self.assertEqual(last.header.frame_id, "a/odom")
        # The two rovers, fed the same commands: the same states, bit for bit.
        self.assertEqual(sorted(a), sorted(b))
        for t in a:
            self.assertEqual(a[t].wrenches, b[t].wrenches)
            self.assertEqual(a[t].sinkage, b[t].sinkage)
        # Driving straight along x on level ground, each wheel's hub frame is the world's axes: its
        # hub-frame wrench reads as its world one (load along z, drawbar pull along x).
        s = a[max(a)]
        for world, hub in zip(s.wrenches, s.hub_wrenches):
            for axis in "xyz":
                self.assertAlmostEqual(getattr(hub.force, axis), getattr(world.force, axis), delta=1e-4 * MASS * G)
                self.assertAlmostEqual(getattr(hub.torque, axis), getattr(world.torque, axis), delta=1e-3)
            self.assertGreater(hub.force.z, 0.2 * MASS * G)
        # A command of the wrong length, and a Twist in lock-step, are rejected and counted.
        bad = RoverCommand()
        bad.wheel_speeds = [1.0, 2.0]
        twist = rospy.Publisher("/a/cmd_vel", Twist, queue_size=1)
        wait_for(lambda: twist.get_num_connections() > 0, 10, "cmd_vel")
        pubs["a"].publish(bad)
        twist.publish(Twist())
        stamp = stamp_at(3.01)
        wait_for(lambda: stamp in got["a"]["state"], 30, "the period the bad command still advanced")
        with lock:
            spin = got["a"]["state"][stamp].spin
        for w in spin:
            self.assertAlmostEqual(w, v / radius, places=9)  # the last good command held


if __name__ == "__main__":
    rospy.init_node("test_rover")
    rostest.rosrun("fedem_terramechanics", "rover", Rover)
