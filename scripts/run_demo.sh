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
LOG=$OUT/demo_roslaunch.log
roslaunch --screen fedem_terramechanics record.launch bag:="$OUT/demo.bag" csv:="$OUT/sweep.csv" \
  ${1:+config:=$(realpath "$1")} > "$LOG" 2>&1 || true
grep -E "fedem_sim: (wheel|reached|run stopped)|\[FATAL\]" "$LOG" | sed -E 's/^[^]]*\]: //; s/\x1b\[[0-9;]*m//g' || true
wall=$SECONDS
for i in $(seq 50); do [[ -f $OUT/demo.bag ]] && break; sleep 0.2; done
[[ -f $OUT/sweep.csv ]] || { echo "run_demo: the sweep did not finish; see $LOG" >&2; exit 1; }
echo "Slip sweep (means over the second half of each segment):"
python3 - "$OUT/sweep.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print("  slip   drawbar pull N   sd N   vertical force N   sinkage mm   torque N m")
for r in rows:
    print("  %4.2f %16.1f %6.1f %18.1f %12.2f %12.2f" % (float(r["slip"]), float(r["drawbar_pull_n"]),
          float(r["drawbar_pull_sd_n"]), float(r["normal_force_n"]), 1e3 * float(r["sinkage_m"]), float(r["torque_nm"])))
PY
echo "Read back from the rosbag:"
python3 "$FEDEM_ROOT/scripts/summarize_bag.py" "$OUT/demo.bag" --csv "$OUT/bag_summary.csv"
echo "run_demo: done in $wall s wall; outputs in $OUT"
