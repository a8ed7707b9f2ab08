#!/usr/bin/env bash
# Kill and resume: a lock-step pass on the sand-pass test bed is killed with SIGKILL (the whole launch:
# ROS master, simulator, controller, rosbag) at a random moment after its first checkpoint, then
# resumed with sand_sweep.py --resume. Its CSV, its last terrain cloud and its final state must be
# byte for byte those of the same pass run without interruption; the killed run's bag is recovered by
# rosbag reindex; a sweep resumed once more keeps the finished pass without running it again.
set -euo pipefail
root=$1 bed=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
export ROS_HOME=$dir/home
py=/usr/bin/python3
sweep=(
  "$py" "$root/scripts/sand_sweep.py" --config "$root/test/fixtures/config/pass_bin.yaml"
  --urdf "$root/test/fixtures/urdf/wheel_small.urdf" --bed "$bed" --slips 0.3 --jobs 1 --end-x 0.2
  --max-time 10 --checkpoint-period 0.5)
tag=pass_s0.30

"${sweep[@]}" --port 11561 --out "$dir/whole" >"$dir/whole.log" 2>&1 || { cat "$dir/whole.log"; exit 1; }

# Every process below $1, from /proc (no procps needed).
descendants() {
  "$py" - "$1" <<'PY'
import os, sys
children = {}
for d in filter(str.isdigit, os.listdir("/proc")):
    try:
        stat = open("/proc/%s/stat" % d).read()
    except (OSError, ValueError):
        continue
    ppid = int(stat.rsplit(")", 1)[1].split()[1])
    children.setdefault(ppid, []).append(int(d))
todo, found = [int(sys.argv[1])], []
while todo:
    for c in children.get(todo.pop(), []):
        found.append(c)
        todo.append(c)
print(" ".join(map(str, found)))
PY
}
setsid "${sweep[@]}" --port 11562 --out "$dir/killed" --bags >"$dir/killed.log" 2>&1 &
pid=$!
for _ in $(seq 1200); do
  [[ -s $dir/killed/${tag}_checkpoint.bin ]] && break
  sleep 0.1
done
[[ -s $dir/killed/${tag}_checkpoint.bin ]] || { echo "FAIL: no checkpoint was written"; cat "$dir/killed.log"; exit 1; }
delay=$(( 10 + RANDOM % 20 ))  # tenths of a second after the first checkpoint (the bag's first chunks in)
sleep "$(printf '%d.%d' $((delay / 10)) $((delay % 10)))"
# shellcheck disable=SC2046
kill -KILL $(descendants "$pid") "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
if [[ -e $dir/killed/$tag.csv ]]; then
  echo "FAIL: the pass had finished before it was killed (a test that kills nothing)"
  exit 1
fi
rows=$(($(wc -l <"$dir/killed/$tag.csv.partial") - 1))
echo "kill_resume: killed $(printf '%d.%d' $((delay / 10)) $((delay % 10))) s after the first checkpoint, $rows rows journalled"

# The killed run's bag: left as .bag.active, recovered by rosbag reindex.
active=$dir/killed/$tag.bag.active
[[ -s $active ]] || { echo "FAIL: the killed run left no $active"; exit 1; }
rosbag reindex "$active" >/dev/null
msgs=$(rosbag info -y -k messages "$active")
[[ $msgs -gt 0 ]] || { echo "FAIL: the recovered bag holds no messages"; exit 1; }
echo "kill_resume: the killed run's bag recovered by rosbag reindex: $msgs messages"

"${sweep[@]}" --port 11562 --out "$dir/killed" --bags --resume >"$dir/resumed.log" 2>&1 ||
  { cat "$dir/resumed.log" "$dir/killed/$tag.log"; exit 1; }
grep -q "fedem_sim: resumed from" "$dir/killed/$tag.log" || { echo "FAIL: the simulator did not resume"; exit 1; }
grep -q "pass_controller: resumed at" "$dir/killed/$tag.log" || echo "kill_resume: (killed before the drive began)"
for f in "$tag.csv" "$tag.csv.cloud_end.csv" "${tag}_checkpoint.bin"; do
  cmp "$dir/whole/$f" "$dir/killed/$f" || { echo "FAIL: $f differs from the uninterrupted pass's"; exit 1; }
done
[[ ! -e $dir/killed/$tag.csv.partial ]] || { echo "FAIL: the finished pass kept its journal"; exit 1; }
echo "kill_resume: the resumed pass's CSV ($(wc -l <"$dir/whole/$tag.csv") lines), last cloud and final state are the uninterrupted pass's, byte for byte"

"${sweep[@]}" --port 11562 --out "$dir/killed" --resume >"$dir/again.log" 2>&1 || { cat "$dir/again.log"; exit 1; }
grep -q "finished before: kept" "$dir/again.log" || { echo "FAIL: a finished pass was run again"; exit 1; }
cmp "$dir/whole/$tag.csv" "$dir/killed/$tag.csv"
echo "kill_resume: resumed again, the finished pass is kept"
