#!/usr/bin/env python3
"""fedem_terramechanics.lock_step_gate without ROS: which states a lock-step controller answers."""
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "src"))
from fedem_terramechanics.lock_step_gate import StateGate  # noqa: E402


class Stamp:
    def __init__(self, t):
        self.t = t

    def __eq__(self, other):
        return isinstance(other, Stamp) and self.t == other.t

    def to_sec(self):
        return self.t


class Header:
    def __init__(self, t):
        self.stamp = Stamp(t)


class State:
    def __init__(self, t, sender="/fedem_sim"):
        self.header = Header(t)
        if sender is not None:
            self._connection_header = {"callerid": sender}


class Connection:
    def __init__(self, endpoint_id):
        self.endpoint_id = endpoint_id


class Impl:
    def __init__(self):
        self.connections = []


class Publisher:
    def __init__(self):
        self.impl = Impl()

    def connect(self, node):
        self.impl.connections.append(Connection(node))

    def get_num_connections(self):
        return len(self.impl.connections)


class Clock:
    def __init__(self):
        self.now = 100.0

    def __call__(self):
        return self.now


class StateGateTest(unittest.TestCase):
    def setUp(self):
        self.pub, self.clock, self.warnings = Publisher(), Clock(), []
        self.gate = StateGate(self.pub, resend_after_s=2.0, clock=self.clock, warn=self.warnings.append)

    def test_an_answer_waits_for_the_simulator_not_for_any_subscriber(self):
        # rosbag record subscribed first: an answer now would reach the bag alone.
        self.pub.connect("/record")
        self.assertFalse(self.gate.admit(State(0.0)))
        self.clock.now += 0.5
        self.assertFalse(self.gate.admit(State(0.0)))  # the simulator's repeat: still not connected
        self.pub.connect("/fedem_sim")
        self.clock.now += 0.5
        self.assertTrue(self.gate.admit(State(0.0)))  # its next repeat is answered
        self.assertTrue(self.gate.admit(State(0.01)))
        self.assertFalse(self.gate.admit(State(0.01, sender="/fedem_sim")))
        self.assertEqual(self.warnings, [])

    def test_each_stamp_once_and_again_only_when_the_answer_seems_lost(self):
        self.pub.connect("/fedem_sim")
        self.assertTrue(self.gate.admit(State(0.0)))
        for _ in range(3):  # repeats within 2 s: the answer may be on its way
            self.clock.now += 0.5
            self.assertFalse(self.gate.admit(State(0.0)))
        self.clock.now += 0.6  # 2.1 s without a new state: lost, answered again, with a warning
        self.assertTrue(self.gate.admit(State(0.0)))
        self.assertEqual(len(self.warnings), 1)
        self.assertIn("answering it again", self.warnings[0])
        self.clock.now += 0.5
        self.assertFalse(self.gate.admit(State(0.0)))  # and the clock starts again from there
        self.assertTrue(self.gate.admit(State(0.02)))
        self.assertTrue(self.gate.admit(State(0.0)))  # an earlier stamp (a reset): answered

    def test_states_through_a_relay_are_answered_on_any_connection_after_a_wait(self):
        self.pub.connect("/fedem_sim")  # the simulator takes the commands; a relay sends its states
        for _ in range(4):  # 1.5 s of repeats: waiting for the sender to subscribe
            self.assertFalse(self.gate.admit(State(0.0, sender="/relay")))
            self.clock.now += 0.5
        self.assertTrue(self.gate.admit(State(0.0, sender="/relay")))  # 2 s: any connection from now on
        self.assertEqual(len(self.warnings), 1)
        self.assertIn("/relay", self.warnings[0])
        self.assertTrue(self.gate.admit(State(0.01, sender="/relay")))  # at once
        self.assertEqual(len(self.warnings), 1)

    def test_without_connection_details_any_connection_will_do(self):
        class Bare:
            n = 0

            def get_num_connections(self):
                return self.n

        bare = Bare()
        gate = StateGate(bare, clock=self.clock)
        self.assertFalse(gate.admit(State(0.0, sender=None)))
        bare.n = 1
        self.assertTrue(gate.admit(State(0.0, sender=None)))
        self.assertFalse(gate.admit(State(0.0, sender=None)))


if __name__ == "__main__":
    unittest.main()
