#!/usr/bin/env python3
"""The rover through the co-simulation interface: a rover node whose terrain is a terrain node's
reproduces the rover node with its own terrain (the same scene, both in lock-step, fed the same
commands), at rest and driving; a terrain node that does not fit the rover (vertical masses other
than its shares) or that is not there is refused by name, exit 1."""
import math
import os
import subprocess
import sys
import threading
import unittest

import rospkg
import rospy
import rostest
import yaml
from fedem_terramechanics import paths
from fedem_terramechanics.msg import RoverCommand, RoverState
from nav_msgs.msg import Odometry

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ros_test_util import wait_for  # noqa: E402
from test_rover import stamp_at, yaw_of, MASS, G  # noqa: E402

SCENE = os.path.join(rospkg.RosPack().get_path("fedem_terramechanics"), "config", "rover_hard_terrain.yaml")


def start(binary, name, section, params):
    """Starts a node (namespace /name, node fedem_<binary's kind>) with the scene and `params` in its
    `section`; returns the process."""
    with open(SCENE) as f:
        scene = yaml.safe_load(f)
    scene.setdefault(section, {}).update(params)
    node = "fedem_rover" if binary == "rover_node" else "fedem_terrain"
    rospy.set_param("/%s/%s" % (name, node), scene)
    env = dict(os.environ, ROS_NAMESPACE="/" + name)
    return subprocess.Popen([paths.executable(binary), "__name:=" + node], env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)


def rover_node(name, params, timeout=60):
    """Runs a rover node (namespace /name) with the scene and `params` under rover_node; returns its
    exit code and output."""
    p = start("rover_node", name, "rover_node", params)
    out, _ = p.communicate(timeout=timeout)
    return p.returncode, out


class RoverCosim(unittest.TestCase):
    def test_remote_rover_reproduces_local_rover(self):
        lock = threading.Lock()
        got = {ns: {"state": {}, "odom": {}} for ns in ("remote", "local")}

        def keep(ns, kind):
            def f(m):
                with lock:
                    got[ns][kind][m.header.stamp] = m
            return f

        subs = [rospy.Subscriber("/%s/%s" % (ns, topic), cls, keep(ns, kind), queue_size=100)
                for ns in got for topic, cls, kind in (("rover_state", RoverState, "state"), ("odom", Odometry, "odom"))]
        pubs = {ns: rospy.Publisher("/%s/cmd" % ns, RoverCommand, queue_size=100) for ns in got}
        wait_for(lambda: all(p.get_num_connections() > 0 for p in pubs.values()) and
                 all(s.get_num_connections() > 0 for s in subs), 60, "connections")
        period = 0.01

        def run(first, last, v, w):
            for k in range(first, last):
                cmd = RoverCommand()
                cmd.twist.linear.x, cmd.twist.angular.z = v, w
                for p in pubs.values():
                    p.publish(cmd)
                stamp = stamp_at((k + 1) * period)
                wait_for(lambda: all(stamp in got[ns][kind] for ns in got for kind in ("state", "odom")), 30,
                         "the states at step %d" % k, poll=0.0005)

        run(0, 100, 0.0, 0.0)  # 1 s at rest
        run(100, 200, 0.3, 0.0)  # 1 s straight
        run(200, 250, 0.3, 0.5)  # and turning
        with lock:
            # (the states after each command; the one at t = 0 may go before the test subscribed)
            remote, local = ({t: m for t, m in got[ns]["state"].items() if t.to_sec() > 0} for ns in ("remote", "local"))
            r_odom, l_odom = dict(got["remote"]["odom"]), dict(got["local"]["odom"])
        self.assertEqual(sorted(remote), sorted(local))
        self.assertEqual(len(remote), 250)
        # The poses cross the interface as quaternions (rounded apart from the matrices the local
        # rover keeps, by about 1e-16): the two agree to rounding, far below what a wheel in the wrong
        # place, an exchange out of step, a twist off by a part in a thousand or another mass make.
        worst_f = worst_x = 0.0
        for t in remote:
            for a, b in zip(remote[t].wrenches, local[t].wrenches):
                worst_f = max(worst_f, abs(a.force.x - b.force.x), abs(a.force.y - b.force.y),
                              abs(a.force.z - b.force.z))
            for a, b in zip(remote[t].sinkage, local[t].sinkage):
                self.assertAlmostEqual(a, b, delta=1e-9)
            p, q = r_odom[t].pose.pose.position, l_odom[t].pose.pose.position
            worst_x = max(worst_x, abs(p.x - q.x), abs(p.y - q.y), abs(p.z - q.z))
        print("remote against local rover: largest force difference %.3g N, position %.3g m" % (worst_f, worst_x))
        self.assertLess(worst_f, 1e-7)  # [N] (measured: 1e-11)
        self.assertLess(worst_x, 1e-12)  # [m] (measured: 3e-16)
        last = max(remote)
        self.assertGreater(r_odom[last].pose.pose.position.x, 0.25)  # it drove
        # Turned, each wheel's hub frame is the chassis's heading (level ground; the chassis's roll and
        # pitch tilt it by less than 1e-3): its hub-frame force is its world force turned back by the yaw
        # (turned the wrong way, by twice the yaw: 10 % of the force and more).
        yaw = yaw_of(l_odom[last].pose.pose.orientation)
        self.assertGreater(yaw, 0.05)
        c, s = math.cos(yaw), math.sin(yaw)
        for world, hub in zip(local[last].wrenches, local[last].hub_wrenches):
            f = world.force
            tol = 1e-2 * math.sqrt(f.x * f.x + f.y * f.y + f.z * f.z)
            self.assertAlmostEqual(hub.force.x, c * f.x + s * f.y, delta=tol)
            self.assertAlmostEqual(hub.force.y, -s * f.x + c * f.y, delta=tol)
            self.assertAlmostEqual(hub.force.z, f.z, delta=tol)
        rest = [remote[t] for t in remote if 0.5 < t.to_sec() <= 1.0 + 1e-9]
        carried = sum(sum(w.force.z for w in s.wrenches) for s in rest) / len(rest)
        self.assertAlmostEqual(carried, MASS * G, delta=0.01 * MASS * G)

    def test_terrain_node_that_does_not_fit_is_refused(self):
        code, out = rover_node("misfit", {"terrain_node": "/heavy/fedem_terrain", "terrain_timeout_s": 30.0})
        self.assertEqual(code, 1, out)
        self.assertIn("terrain node /heavy/fedem_terrain: wheel_fl vertical mass", out)
        self.assertIn("the rover's share, 10", out)
        code, out = rover_node("alone", {"terrain_node": "/nowhere/fedem_terrain", "terrain_timeout_s": 1.0})
        self.assertEqual(code, 1, out)
        self.assertIn("no terrain node /nowhere/fedem_terrain", out)

    def test_a_terrain_node_that_falls_silent_ends_the_run(self):
        terrain = start("terrain_node", "silent", "cosim", {
            "body_links": ["wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr"], "vertical_masses_kg": [10.0],
            "exchange_period_s": 1.0e-3})
        rover = start("rover_node", "silent_rover", "rover_node", {
            "terrain_node": "/silent/fedem_terrain", "terrain_timeout_s": 2.0, "real_time_factor_cap": 1.0})
        try:
            wait_for(lambda: rospy.has_param("/silent_rover/fedem_rover/loaded/wheel_links"), 60, "the rover")
            rospy.sleep(1.0)
            self.assertIsNone(rover.poll())  # driving on the terrain node's terrain
            terrain.kill()
            out, _ = rover.communicate(timeout=30)
        finally:
            for p in (terrain, rover):
                if p.poll() is None:
                    p.kill()
        self.assertEqual(rover.returncode, 2, out)
        self.assertIn("terrain node /silent/fedem_terrain", out)
        self.assertIn("no answer on /silent/body_wrenches within 2", out)


if __name__ == "__main__":
    rospy.init_node("test_rover_cosim")
    rostest.rosrun("fedem_terramechanics", "rover_cosim", RoverCosim)
