#!/usr/bin/env bash
# The installed package (catkin_make install) in an environment that has nothing else of this
# workspace: the package found is the installed one; the hard-terrain slip sweep (the simulator and
# the example controller with its Python helpers) runs to its table; the sand scene's launch file
# publishes the wrench (rostest). Exit 77 (skipped) when the workspace is not installed.
#   check_install_space.sh INSTALL_PREFIX SOURCE_DIR TEST_BED
set -euo pipefail
prefix=$1 src=$2 bed=$3
if [[ ! -f $prefix/setup.bash || ! -x $prefix/lib/fedem_terramechanics/sim_node ]]; then
  echo "SKIPPED: $prefix holds no installed fedem_terramechanics (run catkin_make install)"
  exit 77
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
env -i HOME="$tmp" PATH=/usr/bin:/bin ROS_HOME="$tmp/ros_home" ROS_IP=127.0.0.1 \
    PREFIX="$prefix" SRC="$src" BED="$bed" TMP="$tmp" bash -c '
  set -eo pipefail
  source "$PREFIX/setup.bash"
  where=$(rospack find fedem_terramechanics)
  [[ $where == "$PREFIX/share/fedem_terramechanics" ]] || { echo "FAIL: rospack finds $where"; exit 1; }
  export ROS_MASTER_URI=http://localhost:11537
  timeout 150 roslaunch -p 11537 fedem_terramechanics slip_sweep.launch "slips:=[0.0, 0.3]" segment_time:=0.3 \
    csv:="$TMP/sweep.csv" > "$TMP/sweep.log" 2>&1 || { tail -30 "$TMP/sweep.log"; echo "FAIL: slip_sweep.launch"; exit 1; }
  [[ $(wc -l < "$TMP/sweep.csv") == 3 ]] || { cat "$TMP/sweep.log"; echo "FAIL: no sweep table"; exit 1; }
  echo "installed slip_sweep.launch: $(tail -1 "$TMP/sweep.csv")"
  timeout 200 rostest "$SRC/test/ros/installed_sand.test" config:="$SRC/test/fixtures/config/pass_bin.yaml" \
    urdf:="$SRC/test/fixtures/urdf/wheel_small.urdf" bed:="$BED" > "$TMP/sand.log" 2>&1 ||
    { tail -40 "$TMP/sand.log"; echo "FAIL: installed sand_bin.launch"; exit 1; }
  grep -E "^ \* RESULT|SUMMARY" "$TMP/sand.log" || true
'
echo "OK: the installed package launches, drives and publishes"
