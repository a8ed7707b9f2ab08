#!/usr/bin/env python3
"""The co-simulation interface (terrain_node): the reference client's rig through the exchange is the
rig in process; refused exchanges say why and step nothing, a repeated one is answered again; bad
set-ups, a silent partner and a terrain that stops end the node with their exit codes and messages."""
import math
import os
import re
import subprocess
import sys
import threading
import time
import unittest

import rospkg
import rospy
import rostest
import yaml
from fedem_terramechanics import paths
from fedem_terramechanics.cosim_rig import ExchangeError, Exchanger, RigClient
from fedem_terramechanics.msg import WheelCommand, WheelState
from geometry_msgs.msg import Pose, Twist

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ros_test_util import wait_for  # noqa: E402

PKG = rospkg.RosPack().get_path("fedem_terramechanics")
LOAD = 1295.0


def body(x, z, q=(1.0, 0.0, 0.0, 0.0)):
    pose, twist = Pose(), Twist()
    pose.position.x, pose.position.z = x, z
    pose.orientation.w, pose.orientation.x, pose.orientation.y, pose.orientation.z = q
    return pose, twist


class Cosim(unittest.TestCase):
    def test_the_rig_through_the_exchange_is_the_rig_in_process(self):
        # One terrain step per exchange and per lock-step period: each step's forces and the wheel's
        # path agree to rounding (the pose goes through a quaternion), through lowering, loading and
        # driving at slip 0.3 on the hard strip.
        ex = Exchanger("/cosim")
        rig = RigClient(ex, rospy.get_param("/cosim/fedem_terrain/rig", {}))
        w, v = 5.0, 0.7 * 5.0 * ex.radii[0]
        rig.command = (w, v)
        lock, states = threading.Lock(), {}

        def on_state(m):
            with lock:
                states[m.header.stamp] = m

        sub = rospy.Subscriber("/rig/wheel_state", WheelState, on_state, queue_size=100, tcp_nodelay=True)
        pub = rospy.Publisher("/rig/cmd", WheelCommand, queue_size=100)
        wait_for(lambda: pub.get_num_connections() > 0 and sub.get_num_connections() > 0, 30, "the rig")
        steps, phases, worst = 4000, set(), 0.0
        for k in range(steps):
            cmd = WheelCommand()
            cmd.header.stamp = ex.stamp()
            cmd.angular_velocity, cmd.linear_velocity = w, v
            stamp = ex.stamp() + rospy.Duration(0, 200000)
            pub.publish(cmd)
            a = rig.step()
            wait_for(lambda: stamp in states, 30, "the rig's state at step %d" % k, poll=0.0002)
            with lock:
                s = states.pop(stamp)
            phases.add(s.phase)
            self.assertEqual(s.phase, rig.phase, "step %d" % k)
            self.assertEqual(s.contact_count, a.contact_count[0], "step %d" % k)
            for mine, theirs in ((a.wrenches[0].force.z, s.normal_force),
                                 (a.gross_traction[0] - abs(a.resistance[0]), s.drawbar_pull),
                                 (-a.wrenches[0].torque.y, s.driving_torque)):
                worst = max(worst, abs(mine - theirs))
                self.assertLess(abs(mine - theirs), 1e-6 * LOAD, "step %d: %r against %r" % (k, mine, theirs))
            self.assertAlmostEqual(rig.px, s.wheel_position.x, delta=1e-9)
            self.assertAlmostEqual(rig.pz, s.wheel_position.z, delta=1e-9)
        print("largest difference of a force or torque over %d steps: %.3g" % (steps, worst))
        self.assertEqual(phases, {"lowering", "loading", "driving"})
        self.assertEqual(rig.phase, "driving")
        self.assertAlmostEqual(a.wrenches[0].force.z, LOAD, delta=0.05 * LOAD)  # carried
        self.assertGreater(a.gross_traction[0], 100.0)  # driven at slip 0.3

    def test_refused_exchanges_say_why_and_step_nothing(self):
        ex = Exchanger("/refusals")
        at_rest = body(0.0, 0.16 - 0.001)  # 1 mm into the strip
        first = ex.exchange(*[[b] for b in at_rest])
        self.assertGreater(first.wrenches[0].force.z, 0.0)
        ex.count = 0  # the exchange just answered, again: the same answer
        self.assertEqual(ex.exchange(*[[b] for b in at_rest]).wrenches, first.wrenches)

        def refused(poses, twists, says, names=None, count=None):
            saved_names, saved_count = ex.names, ex.count
            ex.names = names or ex.names
            ex.count = saved_count if count is None else count
            try:
                ex.exchange(poses, twists)
                self.fail("accepted: " + says)
            except ExchangeError as e:
                self.assertIn(says, str(e))
            finally:
                ex.names, ex.count = saved_names, saved_count

        refused(*[[b] for b in at_rest], "an exchange stamped t = 0.002000000 s; the terrain is at t = 0.001",
                count=2)
        refused(*[[b] for b in at_rest], "body 0 of the exchange is 'front'; the terrain's body 0 is 'wheel'",
                names=["front"])
        refused([at_rest[0]] * 2, [at_rest[1]] * 2, "an exchange of 1 names, 2 poses and 2 twists")
        refused([body(0.0, 0.159, (2.0, 0.0, 0.0, 0.0))[0]], [Twist()],
                "body 'wheel' of the exchange has an orientation quaternion of norm 2, not 1")
        refused([body(math.nan, 0.159)[0]], [Twist()], "body 'wheel' of the exchange has a pose or twist that is")
        # Nothing refused was stepped: the next exchange is the one at t = 0.001 s.
        self.assertEqual(ex.exchange(*[[b] for b in at_rest]).error, "")
        self.assertEqual(ex.count, 2)
        on = ex.height(1.0, 0.0, 0.16, 0.075)
        self.assertEqual((on.surface_z, on.highest_z, on.soft), (0.0, 0.0, False))
        self.assertTrue(math.isnan(ex.height(100.0, 0.0, 0.16, 0.075).surface_z))

    def run_node(self, params, partner=None, timeout=60):
        """terrain_node in a namespace of its own with the hard-terrain scene changed by `params`
        ({"cosim/timeout_s": 1, ...}); `partner(namespace)` runs beside it. Exit code and output."""
        Cosim.count = getattr(Cosim, "count", 0) + 1
        name = "bad_%d" % Cosim.count
        with open(os.path.join(PKG, "config/hard_terrain.yaml")) as f:
            scene = yaml.safe_load(f)
        for path, value in params.items():
            d = scene
            keys = path.split("/")
            for k in keys[:-1]:
                d = d.setdefault(k, {})
            d[keys[-1]] = value
        rospy.set_param("/%s/fedem_terrain" % name, scene)
        env = dict(os.environ, ROS_NAMESPACE="/" + name)
        p = subprocess.Popen([paths.executable("terrain_node")], env=env, stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True)
        if partner:
            partner("/" + name)
        out, _ = p.communicate(timeout=timeout)
        return p.returncode, out

    def test_bad_set_ups_are_refused_by_name(self):
        for params, says in (
                ({"cosim/body_links": ["front"]}, "URDF wheel link 'front': no such link"),
                ({"cosim/body_links": ["carriage"]}, "URDF wheel link 'carriage': is the root link"),
                ({"cosim/exchange_period_s": 0.00025}, "is not a whole number of the terrain's steps"),
                ({"cosim/vertical_masses_kg": [10.0, 20.0]}, "cosim.vertical_masses_kg"),
                ({"cosim/body_links": ["wheel", "wheel"]}, "cosim.body_links"),
                ({"cosim/bogus": 1}, "cosim.bogus is not a known parameter"),
                ({"terrain/model": "sand"}, "terrain.model")):
            code, out = self.run_node(params)
            self.assertEqual(code, 1, out)
            self.assertIn(says, out)

    def test_a_silent_partner_ends_the_run(self):
        t0 = time.time()
        code, out = self.run_node({"cosim/timeout_s": 1.0})
        self.assertEqual(code, 3, out)
        self.assertIn("no exchange on /bad_", out)
        self.assertLess(time.time() - t0, 30.0)

    def test_a_terrain_that_stops_answers_why_and_keeps_its_state(self):
        said = []

        def partner(ns):
            ex = Exchanger(ns)
            try:
                ex.exchange(*[[b] for b in body(0.0, 0.08)])  # half the radius into the ground
            except ExchangeError as e:
                said.append(str(e))

        code, out = self.run_node({"cosim/state_file": "cosim_test_stop.bin"}, partner)
        self.assertEqual(code, 2, out)
        self.assertEqual(len(said), 1)
        self.assertIn("at t = 0 s: body 0: contact overlap", said[0])
        self.assertIn("exceeds guards.max_overlap_fraction = 0.25", said[0])
        saved = re.search(r"last good state saved to (\S+cosim_test_stop\.bin)", out)
        self.assertIsNotNone(saved, out)
        self.assertTrue(os.path.exists(saved.group(1)))
        os.remove(saved.group(1))


if __name__ == "__main__":
    rospy.init_node("test_cosim")
    rostest.rosrun("fedem_terramechanics", "cosim", Cosim)
