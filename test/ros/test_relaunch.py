#!/usr/bin/env python3
"""A roscore that stays up: sim.launch launched, stopped and launched again (the parameters the first
run left behind must not stop the second), and a respawned simulator (killed, restarted by roslaunch
with its own parameters still on the server) that runs again from t = 0."""
import os
import signal
import subprocess
import sys
import threading
import unittest

import rosnode
import rospy
import rostest
from geometry_msgs.msg import WrenchStamped

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ros_test_util import wait_for  # noqa: E402

TOPIC = "/fedem/wheel_wrench"


class Relaunch(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.wrenches = []
        self.restarts = 0
        self.sub = rospy.Subscriber(TOPIC, WrenchStamped, self.on_wrench)
        self.launches = []

    def tearDown(self):
        for p in self.launches:
            self.stop(p)

    def on_wrench(self, m):
        with self.lock:
            t = m.header.stamp.to_sec()
            if self.wrenches and t < self.wrenches[-1][0]:
                self.restarts += 1  # time went back: a new simulator from t = 0
            self.wrenches.append((t, m.header.frame_id))

    def launch(self, *args):
        p = subprocess.Popen(["roslaunch", "fedem_terramechanics", "sim.launch", "use_sim_time:=false"] + list(args),
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, start_new_session=True)
        self.launches.append(p)
        return p

    def stop(self, p):
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGINT)
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()
        out = p.stdout.read() if p.stdout else ""
        return out

    def wrench_after(self, what, p):
        """The wrenches once more than five have come after now, from the launch p (which must live)."""
        with self.lock:
            self.wrenches.clear()

        def got():
            if p.poll() is not None:
                raise AssertionError("roslaunch exited (%s) while waiting for %s:\n%s"
                                     % (p.returncode, what, p.stdout.read()[-3000:]))
            with self.lock:
                return len(self.wrenches) > 5
        wait_for(got, 60, what)
        with self.lock:
            return list(self.wrenches)

    def test_relaunch_and_respawn(self):
        first = self.launch()
        self.wrench_after("the first launch's wrench", first)
        self.stop(first)
        # The parameters of the first run are still on the server; the second starts all the same.
        self.assertTrue(rospy.has_param("/fedem/fedem_sim/loaded/wheel_radius_m"))
        second = self.launch()
        w = self.wrench_after("the relaunch's wrench", second)
        self.assertEqual(w[-1][1], "fedem/wheel_hub")
        self.stop(second)

        third = self.launch("respawn:=true")
        self.wrench_after("the respawnable simulator's wrench", third)
        # Far enough on that the respawned simulator (real time, from t = 0) cannot pass this stamp
        # before the test's subscriber has reconnected to it: its stamps are seen to go back.
        wait_for(lambda: self.latest_stamp() > 2.0, 60, "2 s of simulated time")
        with self.lock:
            self.restarts = 0
        killed, failed = rosnode.kill_nodes(["/fedem/fedem_sim"])
        self.assertEqual(failed, [], "rosnode kill /fedem/fedem_sim failed")
        # The respawned simulator starts again from t = 0: its wrench's stamps go back, then run on.
        try:
            wait_for(lambda: self.restarts > 0, 60, "the respawned simulator's first states")
        except AssertionError as e:
            with self.lock:
                raise AssertionError("%s (%d wrenches, the last %r)" % (e, len(self.wrenches), self.wrenches[-3:]))
        with self.lock:
            since = len(self.wrenches)
        wait_for(lambda: len(self.wrenches) > since + 10, 60, "the respawned simulator to run on")
        self.assertIsNone(third.poll(), "roslaunch exited after the respawn")

    def latest_stamp(self):
        with self.lock:
            return self.wrenches[-1][0] if self.wrenches else -1.0


if __name__ == "__main__":
    rospy.init_node("test_relaunch")
    rostest.rosrun("fedem_terramechanics", "relaunch", Relaunch)
