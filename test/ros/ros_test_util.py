"""Helpers for the rostests: waiting on conditions with wall-clock timeouts (never a fixed sleep)."""
import time


def wait_for(cond, timeout, what, poll=0.005):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if cond():
            return
        time.sleep(poll)
    raise AssertionError("timed out after %.0f s waiting for %s" % (timeout, what))
