#!/usr/bin/env bash
# The test command: installs what is missing, builds the workspace (this package, and beside it
# test/downstream/fedem_downstream_check, a package that uses this one and has targets named like its
# executables), installs it, and runs every test of both packages through ctest, which fails when any
# test fails and ends with its summary line. The same tests run with `catkin_make run_tests`.
#   scripts/test.sh [CTEST ARGS]     e.g. scripts/test.sh -R hard_terrain
set -eo pipefail
export FEDEM_DOWNSTREAM=1 FEDEM_INSTALL=1
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
# The tests' logs, beds and states in a ROS_HOME of their own, new each run.
export ROS_HOME=$FEDEM_WS/test_ros_home
rm -rf "$ROS_HOME" && mkdir -p "$ROS_HOME"
cd "$FEDEM_WS/build"
ctest --output-on-failure --timeout 900 "$@"
