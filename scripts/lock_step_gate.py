"""Which WheelStates a controller answers with a WheelCommand, so that it drives a lock-step simulator
one control period per state, the same periods on every run.

Each stamp is answered once: a repeated stamp is the simulator waiting for a command (it publishes its
last state again every half second), an earlier one a reset. Nothing is answered while the command
publisher has no connection: the answer would be lost, and the simulator repeats its state.
"""


class StateGate:
    def __init__(self, publisher):
        self.publisher = publisher
        self.last_stamp = None  # the last state answered

    def admit(self, state):
        """True when `state` is to be answered (and is then counted as answered)."""
        if self.last_stamp is not None and state.header.stamp == self.last_stamp:
            return False
        if self.publisher.get_num_connections() == 0:
            return False
        self.last_stamp = state.header.stamp
        return True
