#!/usr/bin/env python3
"""Example controller for rover_node: drive straight at ~speed m/s (geometry_msgs/Twist on cmd_vel,
at ~rate_hz of simulated time) until the chassis reaches ~end_x_m (exit 0), or ~max_time_s of
simulated time pass first (exit 1).

Slip-aware with ~slip_limit > 0: each period it reads the wheels' slip (RoverState) and, while
their mean exceeds the limit, takes the commanded speed down by ~slow_down (a fraction), to no less
than ~min_fraction of ~speed; below the limit it brings it back up at the same rate. A rover that
digs in on soft ground so spins its wheels less. Every tenth of the way it prints a line: x, the speed
measured and commanded, the mean slip.
"""
import math
import sys

import rospy
from fedem_terramechanics.msg import RoverState
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry


class Controller:
    def __init__(self):
        self.speed = float(rospy.get_param("~speed", 0.3))
        self.end_x = float(rospy.get_param("~end_x_m", 1.0))
        self.max_time = float(rospy.get_param("~max_time_s", 30.0))
        self.rate = float(rospy.get_param("~rate_hz", 20.0))
        self.slip_limit = float(rospy.get_param("~slip_limit", 0.0))
        self.slow_down = float(rospy.get_param("~slow_down", 0.05))
        self.min_fraction = float(rospy.get_param("~min_fraction", 0.25))
        for name, v, ok in (("~speed", self.speed, abs(self.speed) <= 5.0), ("~rate_hz", self.rate, self.rate > 0.0),
                            ("~slip_limit", self.slip_limit, 0.0 <= self.slip_limit <= 1.0),
                            ("~slow_down", self.slow_down, 0.0 < self.slow_down < 1.0),
                            ("~min_fraction", self.min_fraction, 0.0 < self.min_fraction <= 1.0)):
            if not (math.isfinite(v) and ok):
                rospy.logfatal("rover_controller: %s = %r is out of range" % (name, v))
                sys.exit(1)
        self.command = self.speed
        self.odom = self.state = None
        self.start_x = None
        self.next_report = 0.1
        self.pub = rospy.Publisher("cmd_vel", Twist, queue_size=10)
        rospy.Subscriber("odom", Odometry, self.on_odom, queue_size=10)
        rospy.Subscriber("rover_state", RoverState, self.on_state, queue_size=10)

    def on_odom(self, m):
        self.odom = m

    def on_state(self, m):
        self.state = m

    def step(self):
        """One control period; the exit code once the drive is over, else None."""
        if self.odom is None:
            return None
        x = self.odom.pose.pose.position.x
        if self.start_x is None:
            self.start_x = x
        slip = sum(self.state.slip) / len(self.state.slip) if self.state and self.state.slip else 0.0
        if self.slip_limit > 0.0:
            if slip > self.slip_limit:
                self.command = max(self.min_fraction * self.speed, self.command * (1.0 - self.slow_down))
            else:
                self.command = min(self.speed, self.command * (1.0 + self.slow_down))
        t = Twist()
        t.linear.x = self.command
        self.pub.publish(t)
        frac = (x - self.start_x) / (self.end_x - self.start_x) if self.end_x > self.start_x else 1.0
        if frac >= self.next_report:
            print("rover: %3.0f %% x %.3f m  speed %.3f m/s (commanded %.3f)  slip %.3f" %
                  (100 * min(frac, 1.0), x, self.odom.twist.twist.linear.x, self.command, slip), flush=True)
            self.next_report = math.floor(frac * 10 + 1e-9) / 10 + 0.1
        if x >= self.end_x:
            return 0
        if self.odom.header.stamp.to_sec() > self.max_time:
            rospy.logerr("rover_controller: x = %.3f m after %.1f s (end %.3f m)" % (x, self.max_time, self.end_x))
            return 1
        return None


def main():
    rospy.init_node("rover_controller")
    c = Controller()
    rate = rospy.Rate(c.rate)  # simulated time when /use_sim_time
    code = None
    while code is None and not rospy.is_shutdown():
        code = c.step()
        try:
            rate.sleep()
        except rospy.ROSInterruptException:
            break
    c.pub.publish(Twist())  # stop
    return 1 if code is None else code


if __name__ == "__main__":
    sys.exit(main())
