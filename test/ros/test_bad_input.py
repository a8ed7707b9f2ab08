#!/usr/bin/env python3
"""Bad input makes the node exit non-zero with a message naming what and where; a diverging run
exits 2 and saves its last good state."""
import os
import subprocess
import unittest

import rospkg
import rospy
import rostest
import yaml
from fedem_terramechanics import paths

PKG = rospkg.RosPack().get_path("fedem_terramechanics")


def node_binary():
    return paths.executable("sim_node")


def read(rel):
    with open(os.path.join(PKG, rel)) as f:
        return f.read()


class BadInput(unittest.TestCase):
    count = 0

    def run_node(self, urdf=None, params=None, timeout=60, base="config/hard_terrain.yaml"):
        BadInput.count += 1
        name = "bad_%d" % BadInput.count
        if urdf is not None:
            rospy.set_param("/%s/robot_description" % name, urdf)
        scene = yaml.safe_load(read(base))
        for path, value in (params or {}).items():
            d = scene
            keys = path.split("/")
            for k in keys[:-1]:
                d = d.setdefault(k, {})
            d[keys[-1]] = value
        rospy.set_param("/%s/%s" % (name, name), scene)  # the node's private namespace is /name/name
        env = dict(os.environ, ROS_NAMESPACE="/" + name)
        p = subprocess.run([node_binary(), "__name:=" + name], env=env, capture_output=True, text=True,
                           timeout=timeout)
        return p.returncode, p.stdout + p.stderr

    def test_bad_urdf_names_link_and_problem(self):
        code, out = self.run_node(read("test/fixtures/urdf/wheel_invalid_fixed_joint.urdf"))
        self.assertEqual(code, 1, out)
        self.assertIn("URDF wheel link 'wheel'", out)
        self.assertIn("must be continuous or revolute", out)
        code, out = self.run_node(read("test/fixtures/urdf/wheel_invalid_malformed.urdf"))
        self.assertEqual(code, 1, out)
        self.assertIn("malformed URDF", out)

    def test_missing_robot_description(self):
        code, out = self.run_node(None)
        self.assertEqual(code, 1, out)
        self.assertIn("no robot_description", out)

    def test_bad_config_lists_every_problem(self):
        code, out = self.run_node(read("urdf/single_wheel_rig.urdf"),
                                  {"rig/vertical_load_n": -5.0, "integrator/time_stepp_s": 1e-4,
                                   "terrain/model": "quicksand"})
        self.assertEqual(code, 1, out)
        self.assertIn("rig.vertical_load_n = -5 not in (0, 1e7]", out)
        self.assertIn("integrator.time_stepp_s is not a known parameter", out)
        self.assertIn("terrain.model = 'quicksand' is not a terrain model (valid: rigid, dem, wong_reece)", out)

    def test_unstable_time_step_is_refused(self):
        code, out = self.run_node(read("urdf/single_wheel_rig.urdf"), {"integrator/time_step_s": 0.05})
        self.assertEqual(code, 1, out)
        self.assertIn("exceeds the stability limit", out)
        self.assertIn("largest allowed step", out)

    def test_a_load_the_wong_reece_soil_cannot_carry_is_refused(self):
        # Dry sand does not carry the seed's 1295 N on this wheel within half its radius (the regime map,
        # scripts/wong_reece_regimes.sh): the node says so at set-up instead of publishing a sinkage.
        code, out = self.run_node(read("urdf/single_wheel_rig.urdf"), {"terrain/wong_reece/soil": "dry_sand"},
                                  base="config/wong_reece.yaml")
        self.assertEqual(code, 1, out)
        self.assertIn("terrain.wong_reece:", out)
        self.assertIn("raise max_sinkage_fraction", out)

    def test_divergence_exits_2_and_saves_the_last_good_state(self):
        state = os.path.join(os.environ.get("ROS_HOME", "/tmp"), "diverged_state.bin")
        if os.path.exists(state):
            os.remove(state)
        code, out = self.run_node(read("urdf/single_wheel_rig.urdf"),
                                  {"rig/vertical_load_n": 2.0e6, "integrator/time_step_s": 1.0e-5,
                                   "integrator/allow_unstable_time_step": True, "node/state_file": state})
        self.assertEqual(code, 2, out)
        self.assertIn("run stopped", out)
        self.assertIn("guards.max_overlap_fraction", out)
        self.assertTrue(os.path.exists(state), out)

    def test_a_silent_lock_step_controller_ends_the_run_with_a_checkpoint_to_resume(self):
        checkpoint = os.path.join(os.environ.get("ROS_HOME", "/tmp"), "silent_checkpoint.bin")
        if os.path.exists(checkpoint):
            os.remove(checkpoint)
        params = {"node/lock_step": True, "node/lock_step_timeout_s": 1.5, "node/checkpoint_file": checkpoint}
        code, out = self.run_node(read("urdf/single_wheel_rig.urdf"), params)
        self.assertEqual(code, 3, out)
        self.assertIn("no fedem_terramechanics/WheelCommand on /bad_", out)
        self.assertIn("(node.lock_step_timeout_s); the run ends at t = 0.000000 s", out)
        self.assertTrue(os.path.exists(checkpoint), out)
        params["node/resume"] = True
        code, out = self.run_node(read("urdf/single_wheel_rig.urdf"), params)
        self.assertEqual(code, 3, out)
        self.assertIn("resumed from " + checkpoint + " at t = 0.000000 s", out)


if __name__ == "__main__":
    rospy.init_node("test_bad_input")
    rostest.rosrun("fedem_terramechanics", "bad_input", BadInput)
