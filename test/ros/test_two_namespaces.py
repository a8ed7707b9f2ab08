#!/usr/bin/env python3
"""Two simulators side by side (namespaces a and b): each publishes, subscribes and serves only names in
its own namespace (besides the ROS-wide /tf, /diagnostics and /rosout), and each broadcasts only tf
frames with its own prefix, hung from the shared world frame."""
import os
import sys
import threading
import unittest

import rosgraph
import rospy
import rostest
from fedem_terramechanics.msg import WheelState
from geometry_msgs.msg import WrenchStamped
from tf2_msgs.msg import TFMessage

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ros_test_util import wait_for  # noqa: E402

ROS_WIDE = {"/tf", "/tf_static", "/diagnostics", "/rosout"}
NODES = {"a": "/a/fedem_sim", "b": "/b/fedem_sim"}


class TwoNamespaces(unittest.TestCase):
    def test_nothing_shared(self):
        lock = threading.Lock()
        seen = {ns: [] for ns in NODES}
        frames = {}  # child frame -> parent frame
        for ns in NODES:
            rospy.Subscriber("/%s/wheel_wrench" % ns, WrenchStamped, lambda m, ns=ns: seen[ns].append(m))

        def on_tf(m):
            with lock:
                for t in m.transforms:
                    frames[t.child_frame_id] = t.header.frame_id
        rospy.Subscriber("/tf", TFMessage, on_tf)
        wait_for(lambda: all(seen.values()), 60, "a wheel_wrench from both simulators")
        states = {ns: rospy.wait_for_message("/%s/wheel_state" % ns, WheelState, 30) for ns in NODES}
        for ns in NODES:
            self.assertEqual(seen[ns][-1].header.frame_id, ns + "/wheel_hub")
            self.assertEqual(states[ns].header.frame_id, "world")

        master = rosgraph.Master("/test_two_namespaces")
        pubs, subs, srvs = master.getSystemState()
        for ns, node in NODES.items():
            names = [name for kind in (pubs, subs, srvs) for name, nodes in kind if node in nodes]
            self.assertIn("/%s/clock" % ns, names)
            self.assertIn("/%s/cmd" % ns, names)
            for name in names:
                if name not in ROS_WIDE:
                    self.assertTrue(name.startswith("/%s/" % ns), "%s uses %s" % (node, name))
        wait_for(lambda: all(("%s/wheel_hub" % ns) in frames for ns in NODES), 30, "both hubs in tf")
        with lock:
            for child, parent in frames.items():
                ns = child.split("/")[0]
                self.assertIn(ns, NODES, "frame %s has no simulator's prefix" % child)
                self.assertTrue(parent == "world" or parent.startswith(ns + "/"), "%s -> %s" % (parent, child))
            self.assertEqual({c for c in frames if c.startswith("a/")},
                             {"a/carriage", "a/wheel", "a/wheel_hub"})


if __name__ == "__main__":
    rospy.init_node("test_two_namespaces")
    rostest.rosrun("fedem_terramechanics", "two_namespaces", TwoNamespaces)
