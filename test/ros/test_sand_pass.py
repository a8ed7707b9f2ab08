#!/usr/bin/env python3
"""One pass from the hard strip into the sand through the node, by the pass controller's own code.

Checks what the seed's experiment must show even on a tiny bin: on the hard strip the wheel carries its
load and pulls mu P; on the sand the mean vertical reaction still equals the load (within 10 % on a bin
this coarse), the drawbar pull is lower than on the hard strip at the same slip, and the wheel sinks;
the pass CSV reads back through scripts/sand_runs.py.
"""
import os
import sys
import time
import unittest

import rospkg
import rospy
import rostest

sys.path.insert(0, os.path.join(rospkg.RosPack().get_path("fedem_terramechanics"), "scripts"))
import pass_controller  # noqa: E402
from fedem_terramechanics import sand_runs  # noqa: E402

LOAD_N = 30.0
MU_HARD = 0.3


class SandPass(unittest.TestCase):
    def test_pass_from_hard_terrain_into_sand(self):
        run = pass_controller.Pass()
        deadline = time.time() + 240
        # (30 s without a state: the simulator has stopped; its output says why)
        while (not rospy.is_shutdown() and run.result is None and time.time() < deadline and
               time.time() - run.last_state_wall < 30.0):
            time.sleep(0.05)
        run.write()
        self.assertEqual(run.result, 0, "the pass did not reach its end (x = %r)" %
                         (run.rows[-1].split(",")[1] if run.rows else None))
        s = sand_runs.summarise(run.csv, 0.0)
        msg = repr(s)
        self.assertGreater(s["samples_hard"], 10, msg)
        self.assertGreater(s["samples_sand"], 10, msg)
        self.assertAlmostEqual(s["hard_normal_force_n"], LOAD_N, delta=0.01 * LOAD_N, msg=msg)
        self.assertAlmostEqual(s["hard_drawbar_pull_n"], MU_HARD * LOAD_N, delta=0.03 * MU_HARD * LOAD_N, msg=msg)
        self.assertAlmostEqual(s["sand_normal_force_n"], LOAD_N, delta=0.10 * LOAD_N, msg=msg)
        self.assertLess(s["sand_drawbar_pull_n"], s["hard_drawbar_pull_n"], msg)
        self.assertGreater(s["sand_sinkage_m"], 0.002, msg)
        self.assertGreater(s["sand_sinkage_m"], s["hard_sinkage_m"], msg)


if __name__ == "__main__":
    rospy.init_node("pass_controller")
    rostest.rosrun("fedem_terramechanics", "sand_pass", SandPass)
