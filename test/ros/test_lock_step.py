#!/usr/bin/env python3
"""Lock-step: two simulators fed the same commands publish bit-identical states; one that waits for a
command repeats its last state and does not advance; a Float64 command, which cannot advance it, is
refused with a message that says what to send instead."""
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
from fedem_terramechanics.msg import WheelCommand, WheelState
from rosgraph_msgs.msg import Log
from std_msgs.msg import Float64

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ros_test_util import wait_for  # noqa: E402

FIELDS = ["phase", "slip", "angular_velocity", "linear_velocity", "drawbar_pull", "gross_traction", "resistance",
          "normal_force", "driving_torque", "sinkage", "contact_count", "step"]


class LockStep(unittest.TestCase):
    def test_bit_identical(self):
        lock = threading.Lock()
        got = {"a": [], "b": []}  # distinct states, in order
        repeats = {"a": 0, "b": 0}

        def cb(ns):
            def f(m):
                with lock:
                    if got[ns] and m.header.stamp <= got[ns][-1].header.stamp:
                        repeats[ns] += 1
                    elif m.header.stamp.to_sec() > 0.0:  # the initial state (t = 0) is not an answer
                        got[ns].append(m)
            return f

        logs = []
        rospy.Subscriber("/rosout", Log, lambda m: logs.append(m) if m.name == "/a/fedem_sim" else None)
        subs = {ns: rospy.Subscriber("/%s/wheel_state" % ns, WheelState, cb(ns)) for ns in "ab"}
        pubs = {ns: rospy.Publisher("/%s/cmd" % ns, WheelCommand, queue_size=10) for ns in "ab"}
        wait_for(lambda: all(p.get_num_connections() > 0 for p in pubs.values()) and
                 all(s.get_num_connections() > 0 for s in subs.values()), 30, "connections")
        with lock:
            got["a"].clear()
            got["b"].clear()
        periods = 120  # 1.2 s: lowering, loading, then 0.2 s driving
        for k in range(periods):
            cmd = WheelCommand()
            cmd.angular_velocity = 5.0 if k > 90 else 0.0
            cmd.linear_velocity = 0.56 if k > 90 else 0.0
            for p in pubs.values():
                p.publish(cmd)
            wait_for(lambda: len(got["a"]) > k and len(got["b"]) > k, 30, "state %d from both" % k)
        a, b = got["a"], got["b"]
        self.assertEqual(len(a), periods)
        for x, y in zip(a, b):
            self.assertEqual(x.header.stamp, y.header.stamp)
            for f in FIELDS:
                self.assertEqual(getattr(x, f), getattr(y, f), "field %s differs at step %d" % (f, x.step))
            self.assertEqual(x.wheel_position, y.wheel_position)
        # One period per command: 120 x 0.01 s of simulated time.
        self.assertAlmostEqual(a[-1].header.stamp.to_sec(), periods * 0.01, places=9)
        self.assertEqual(a[-1].phase, "driving")
        self.assertGreater(a[-1].drawbar_pull, 0.0)
        # Waiting for the next command, each repeats its last state every 0.5 s and stays where it is.
        with lock:
            before = dict(repeats)
        time.sleep(1.3)
        with lock:
            for ns in "ab":
                self.assertGreaterEqual(repeats[ns] - before[ns], 2, ns)
                self.assertEqual(len(got[ns]), periods, ns)
        # A Float64 command does not advance a lock-step simulator: refused, saying what to send.
        w = rospy.Publisher("/a/cmd_angular_velocity", Float64, queue_size=1)
        wait_for(lambda: w.get_num_connections() > 0, 10, "the Float64 subscriber")
        w.publish(Float64(3.0))

        def refused():
            return any("refused a Float64 on /a/cmd_angular_velocity" in m.msg and "WheelCommand on /a/cmd" in m.msg
                       for m in list(logs))
        wait_for(refused, 10, "the refusal in /rosout")
        with lock:
            self.assertEqual(len(got["a"]), periods)
            self.assertEqual(got["a"][-1].angular_velocity, 5.0)


if __name__ == "__main__":
    rospy.init_node("test_lock_step")
    rostest.rosrun("fedem_terramechanics", "lock_step", LockStep)
