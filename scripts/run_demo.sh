#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the default scene headless.
#   scripts/run_demo.sh [SCENE.yaml]     (default config/sand_bin_small.yaml)
# A sand-bin scene (terrain.model dem): makes its bed if it is missing or out of date (make_bed), then
# runs the seed's experiment - one pass per slip 0, 0.1 ... 0.6 from the hard strip into the sand, each
# recorded to a rosbag - prints the table and draws the charts. Outputs in OUT/sand_sweep/.
# Any other scene: the example controller sweeps slip 0 ... 0.6 on one run, recorded to a rosbag, with a
# summary table. Outputs in OUT/: demo.bag, sweep.csv, bag_summary.csv.
# OUT is $FEDEM_OUT, by default the data directory's demo/ ($ROS_HOME/fedem_terramechanics/demo; ROS_HOME
# is ~/.ros unless set). The bed goes where the scene says (relative: under the data directory).
set -eo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
OUT=${FEDEM_OUT:-$FEDEM_DATA/demo}
mkdir -p "$OUT"
SCENE=$(realpath "${1:-$FEDEM_ROOT/config/sand_bin_small.yaml}")
read -r MODEL BIN_X < <(/usr/bin/python3 -c '
import sys, yaml
s = yaml.safe_load(open(sys.argv[1])) or {}
t = s.get("terrain", {}) or {}
print(t.get("model", "rigid"), ((t.get("dem") or {}).get("bin_lo_m") or [0])[0])' "$SCENE")
SECONDS=0
if [[ $MODEL == dem ]]; then
  echo "run_demo: the seed's experiment on $(basename "$SCENE"): bed, then one pass per slip ..."
  "$(catkin_find --first-only --libexec fedem_terramechanics make_bed)" --config "$SCENE"
  status=0
  /usr/bin/python3 "$FEDEM_ROOT/scripts/sand_sweep.py" --config "$SCENE" --out "$OUT/sand_sweep" --bags || status=$?
  /usr/bin/python3 "$FEDEM_ROOT/scripts/plot_sand_sweep.py" "$OUT/sand_sweep" --bin-x "$BIN_X" || status=1
  echo "run_demo: done in $SECONDS s wall; outputs in $OUT/sand_sweep"
  exit $status
fi
rm -f "$OUT/demo.bag"
echo "run_demo: slip sweep on $(basename "$SCENE") ..."
LOG=$OUT/demo_roslaunch.log
roslaunch --screen fedem_terramechanics record.launch bag:="$OUT/demo.bag" csv:="$OUT/sweep.csv" \
  config:="$SCENE" > "$LOG" 2>&1 || true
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
