#!/usr/bin/env python3
"""The example rover controller: it drives the rover to its end, slowing down while the wheels' mean
slip is above its limit (here below the hard strip's creep), never below its floor, and the run is
recorded to a bag as it goes."""
import os
import threading
import unittest

import rospy
import rostest
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry

import sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ros_test_util import wait_for  # noqa: E402


class RoverDrive(unittest.TestCase):
    def test_drives_to_its_end_slip_aware_and_recorded(self):
        lock = threading.Lock()
        commands, odoms = [], []

        def on_cmd(m):
            with lock:
                commands.append(m.linear.x)

        def on_odom(m):
            with lock:
                odoms.append(m)

        rospy.Subscriber("/fedem/cmd_vel", Twist, on_cmd)
        rospy.Subscriber("/fedem/odom", Odometry, on_odom)
        wait_for(lambda: odoms and odoms[-1].pose.pose.position.x >= 0.3, 150, "the rover at x = 0.3 m")
        wait_for(lambda: commands and commands[-1] == 0.0, 30, "the controller's stop")
        with lock:
            moving = [c for c in commands if c > 0.0]
        # Never above its speed nor below its floor (a quarter of it), and slowed down (at least twice
        # by 5 %) while the slip was over the limit. How far depends on when, in wall time, the
        # controller reads the slip that swings about the limit as the rover speeds up and slows
        # down: from 0.19 to the floor of 0.075 m/s on runs of this test.
        self.assertLessEqual(max(moving), 0.3)
        self.assertGreater(max(moving), 0.2)
        self.assertGreaterEqual(min(moving), 0.25 * 0.3 - 1e-12)
        self.assertLess(min(moving), 0.3 * 0.95 * 0.95 + 1e-12)
        self.assertGreater(max(o.twist.twist.linear.x for o in odoms), 0.05)
        # The recorder writes the bag as it goes (BAG.active until it stops, when the launch ends).
        bag = os.path.join(os.environ["ROS_HOME"], "rover_drive_test.bag")
        wait_for(lambda: os.path.exists(bag + ".active") or os.path.exists(bag), 10, "the bag")
        self.assertGreater(os.path.getsize(bag + ".active" if os.path.exists(bag + ".active") else bag), 0)


if __name__ == "__main__":
    rospy.init_node("test_rover_drive")
    rostest.rosrun("fedem_terramechanics", "rover_drive", RoverDrive)
