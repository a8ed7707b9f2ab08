#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the default scene headless: the wheel is
# lowered onto the terrain under its load, then the example controller sweeps slip 0 ... 0.6 at
# w = 5 rad/s, the run is recorded to a rosbag, and a summary table is printed.
# Outputs in _out/: demo.bag, sweep.csv, bag_summary.csv.
set -eo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
OUT=$FEDEM_ROOT/_out
mkdir -p "$OUT"
rm -f "$OUT/demo.bag"
echo "run_demo: slip sweep on $(basename "${1:-config/hard_terrain.yaml}") ..."
SECONDS=0
roslaunch --screen fedem_terramechanics record.launch bag:="$OUT/demo.bag" csv:="$OUT/sweep.csv" \
  ${1:+config:=$(realpath "$1")} 2>&1 | grep -vE '^\s*$|^(started roslaunch|process\[|setting /run_id|SUMMARY|PARAMETERS|NODES|ROS_MASTER_URI|auto-starting|Done checking|Checking log|core service|\s+\*|\s+/|======)' || true
wall=$SECONDS
for i in $(seq 50); do [[ -f $OUT/demo.bag ]] && break; sleep 0.2; done
python3 "$FEDEM_ROOT/scripts/summarize_bag.py" "$OUT/demo.bag" --csv "$OUT/bag_summary.csv"
echo "run_demo: done in $wall s wall; outputs in $OUT"
