"""Helpers for the rostests: waiting on conditions with wall-clock timeouts (never a fixed sleep), and
running a launch file to its end within one."""
import os
import signal
import subprocess
import time


def wait_for(cond, timeout, what, poll=0.005):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if cond():
            return
        time.sleep(poll)
    raise AssertionError("timed out after %.0f s waiting for %s" % (timeout, what))


def run_launch(args, timeout):
    """Runs `roslaunch args...` in its own process group; returns (exit code, output). Past `timeout`
    seconds the whole group is stopped (SIGINT, then SIGKILL: no node outlives the test) and an
    AssertionError carries the output's tail, so that a hang says where it hung."""
    p = subprocess.Popen(["roslaunch"] + list(args), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                         start_new_session=True)
    try:
        out, _ = p.communicate(timeout=timeout)
        return p.returncode, out
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGINT)
        try:
            out, _ = p.communicate(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            out, _ = p.communicate()
        raise AssertionError("roslaunch %s did not finish within %.0f s; its output ends:\n%s"
                             % (" ".join(args), timeout, out[-4000:]))
