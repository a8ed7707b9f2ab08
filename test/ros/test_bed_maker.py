#!/usr/bin/env python3
"""The bed_maker node's make_bed service: makes a tiny bed from a scene, finds it up to date the second
time, answers bad input with success = false and the reason, and keeps serving."""
import os
import unittest

import rospkg
import rospy
import rostest
from fedem_terramechanics.srv import MakeBed

PKG = rospkg.RosPack().get_path("fedem_terramechanics")
TINY = os.path.join(PKG, "test", "fixtures", "config", "tiny_sand_bin.yaml")


class BedMaker(unittest.TestCase):
    def setUp(self):
        rospy.wait_for_service("bed_maker/make_bed", 30)
        self.make = rospy.ServiceProxy("bed_maker/make_bed", MakeBed)
        self.out = os.path.join(os.environ.get("ROS_HOME", "/tmp"), "bed_maker_test", "tiny.fedembed")

    def test_makes_reuses_and_refuses(self):
        r = self.make(TINY, self.out, True)
        self.assertTrue(r.success, r.message)
        self.assertIn("wrote " + self.out, r.message)
        self.assertGreater(r.spheres, 50)
        self.assertTrue(r.steady, r.message)
        self.assertTrue(os.path.getsize(self.out) > 1000)
        again = self.make(TINY, self.out, False)
        self.assertTrue(again.success, again.message)
        self.assertIn("is up to date", again.message)
        rigid = self.make(os.path.join(PKG, "config", "hard_terrain.yaml"), self.out, False)
        self.assertFalse(rigid.success)
        self.assertIn("a bed belongs to a 'dem' terrain", rigid.message)
        missing = self.make("/nonexistent/scene.yaml", self.out, False)
        self.assertFalse(missing.success)
        self.assertIn("/nonexistent/scene.yaml", missing.message)
        nothing = self.make("", self.out, False)
        self.assertFalse(nothing.success)
        self.assertIn("no ~config parameter", nothing.message)
        # Still serving after the refusals.
        self.assertTrue(self.make(TINY, self.out, False).success)


if __name__ == "__main__":
    rospy.init_node("test_bed_maker")
    rostest.rosrun("fedem_terramechanics", "bed_maker_service", BedMaker)
