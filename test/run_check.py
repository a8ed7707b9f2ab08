#!/usr/bin/env python3
"""Runs one check command and writes its JUnit result, so that `catkin_make run_tests`,
`catkin_test_results` and ctest all see it: run_check.py RESULT.xml NAME COMMAND [ARG ...].
Passes the command's output through and exits with its exit code; exit 77 (what it needs is not
there, the message says what) is recorded as skipped and exits 0."""
import os
import subprocess
import sys
import time
from xml.sax.saxutils import escape, quoteattr

SKIPPED = 77


def main(argv):
    if len(argv) < 4:
        print("usage: run_check.py RESULT.xml NAME COMMAND [ARG ...]", file=sys.stderr)
        return 1
    result, name, cmd = argv[1], argv[2], argv[3:]
    start = time.time()
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    out = proc.stdout.decode("utf-8", "replace")
    sys.stdout.write(out)
    took = time.time() - start
    failure = ""
    if proc.returncode == SKIPPED:
        failure = "<skipped message=%s/>" % quoteattr(out.strip().splitlines()[-1] if out.strip() else "skipped")
    elif proc.returncode != 0:
        failure = '<failure message=%s>%s</failure>' % (
            quoteattr("exit code %d" % proc.returncode), escape(out[-8000:]))
    os.makedirs(os.path.dirname(os.path.abspath(result)), exist_ok=True)
    with open(result, "w") as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n'
                '<testsuite name=%s tests="1" failures="%d" errors="0" time="%.3f">\n'
                '  <testcase classname="check" name=%s time="%.3f">%s</testcase>\n</testsuite>\n' %
                (quoteattr(name), int(proc.returncode not in (0, SKIPPED)), took, quoteattr(name), took, failure))
    return 0 if proc.returncode == SKIPPED else proc.returncode


if __name__ == "__main__":
    sys.exit(main(sys.argv))
