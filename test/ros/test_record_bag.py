#!/usr/bin/env python3
"""launch/record.launch runs a short sweep headless, in a namespace of its own, and its rosbag reads
back with the topics of that namespace."""
import os
import sys
import tempfile
import unittest

import rosbag
import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ros_test_util import run_launch  # noqa: E402


class RecordBag(unittest.TestCase):
    def test_bag_reads_back(self):
        d = tempfile.mkdtemp()
        bag_path = os.path.join(d, "run.bag")
        csv_path = os.path.join(d, "sweep.csv")
        _, out = run_launch(["fedem_terramechanics", "record.launch", "bag:=" + bag_path, "csv:=" + csv_path,
                             "slips:=[0.0, 0.3]", "segment_time:=0.4", "ns:=rover"], timeout=150)
        self.assertTrue(os.path.exists(bag_path), out[-3000:])
        states, clocks = [], []
        with rosbag.Bag(bag_path) as bag:
            topics = bag.get_type_and_topic_info().topics
            for t in ["/rover/wheel_state", "/rover/wheel_wrench", "/clock", "/rover/joint_states", "/tf", "/rover/cmd"]:
                self.assertIn(t, topics, "topic %s missing from the bag" % t)
            for topic, m, _ in bag.read_messages(topics=["/rover/wheel_state", "/clock"]):
                (states if topic == "/rover/wheel_state" else clocks).append(m)
        self.assertGreater(len(states), 50)
        t = [c.clock.to_sec() for c in clocks]
        self.assertTrue(all(b >= a for a, b in zip(t, t[1:])))
        driven = [s for s in states if s.phase == "driving" and abs(s.slip - 0.3) < 1e-6]
        self.assertTrue(driven, "no driving at 30 % slip in the bag")
        self.assertGreater(driven[-1].drawbar_pull, 0.0)
        with open(csv_path) as f:
            rows = f.read().strip().splitlines()
        self.assertEqual(len(rows), 3, rows)  # header + two slips


if __name__ == "__main__":
    rospy.init_node("test_record_bag")
    rostest.rosrun("fedem_terramechanics", "record_bag", RecordBag)
