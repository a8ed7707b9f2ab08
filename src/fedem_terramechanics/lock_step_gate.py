"""Which WheelStates a controller answers with a WheelCommand, so that it drives a lock-step simulator
one control period per state, the same periods on every run.

Each stamp is answered once: a repeated stamp is the simulator waiting for a command (it publishes its
last state again every half second), an earlier one a reset. Nothing is answered while the node that
sent the state is not connected to the command publisher: the answer would be lost, and the simulator
repeats its state. (Any connection would not do: with `rosbag record` subscribed to the commands, an
answer sent before the simulator's own subscription was up went to the bag alone, and the simulator
then waited for ever on a stamp already answered.)

Should an answer still be lost, the simulator's repeats of the answered stamp go unanswered for
`resend_after_s` of wall time; then the stamp is answered again, with a warning: a lock-step run
never hangs on a lost message (at worst, were the first answer only late, the simulator would run one
period ahead of the controller from there on). And should the states come through a node that does
not take the commands (a relay), a state left unanswered for `resend_after_s` while the publisher has
other connections makes the gate answer on any connection from then on, with a warning.
"""
import time


def sender_of(msg):
    """The node that published `msg` (rospy puts it in the connection header), or None."""
    header = getattr(msg, "_connection_header", None)
    return header.get("callerid") if header else None


def connected_subscribers(publisher):
    """The nodes connected to `publisher` (rospy's connections name their far end), or None when
    the publisher does not say."""
    impl = getattr(publisher, "impl", None)
    connections = getattr(impl, "connections", None)
    if connections is None:
        return None
    return {c.endpoint_id for c in connections}


class StateGate:
    def __init__(self, publisher, resend_after_s=2.0, clock=time.monotonic, warn=None):
        self.publisher = publisher
        self.resend_after_s = resend_after_s
        self.clock = clock
        self.warn = warn
        self.last_stamp = None  # the last state answered
        self.answered_at = None  # when (clock), for the resend
        self.waiting_since = None  # when a state was first left unanswered for want of a connection
        self.any_connection = False

    def _sender_connected(self, state):
        sender = sender_of(state)
        subscribers = connected_subscribers(self.publisher)
        if self.any_connection or sender is None or subscribers is None:  # (nothing else to go by)
            return self.publisher.get_num_connections() > 0
        if sender in subscribers:
            return True
        now = self.clock()
        if self.waiting_since is None:
            self.waiting_since = now
        if subscribers and now - self.waiting_since >= self.resend_after_s:
            self.any_connection = True
            if self.warn:
                self.warn("lock-step: the states come from %s, which has not subscribed to the commands in %.1f s; "
                          "answering on any connection from now on" % (sender, now - self.waiting_since))
            return True
        return False

    def admit(self, state):
        """True when `state` is to be answered (and is then counted as answered)."""
        repeat = self.last_stamp is not None and state.header.stamp == self.last_stamp
        if repeat and self.clock() - self.answered_at < self.resend_after_s:
            return False
        if not self._sender_connected(state):
            return False
        if repeat and self.warn:
            self.warn("lock-step: no new state %.1f s after answering t = %.6f s; answering it again"
                      % (self.clock() - self.answered_at, state.header.stamp.to_sec()))
        self.waiting_since = None
        self.last_stamp = state.header.stamp
        self.answered_at = self.clock()
        return True
