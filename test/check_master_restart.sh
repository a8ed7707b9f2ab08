#!/usr/bin/env bash
# The ROS master going away and coming back: sim.launch runs on a roscore of its own; the roscore is
# stopped, and the simulator must go on and say that the master does not answer; a new roscore is
# started on the same port, and the simulator must say that this master knows nothing of it and
# write its checkpoint; relaunched with resume:=true, it goes on from that checkpoint.
set -euo pipefail
port=11571
dir=$(mktemp -d)
export ROS_HOME=$dir/home ROS_MASTER_URI=http://localhost:$port
core="" launch=""
cleanup() {
  [[ -n $launch ]] && kill -INT "$launch" 2>/dev/null && wait "$launch" 2>/dev/null
  [[ -n $core ]] && kill -INT "$core" 2>/dev/null && wait "$core" 2>/dev/null
  rm -rf "$dir"
}
trap cleanup EXIT
# waits up to $1 s for the command after it to succeed
within() {
  local t=$1
  shift
  for _ in $(seq $((t * 5))); do "$@" >/dev/null 2>&1 && return 0; sleep 0.2; done
  return 1
}
start_core() {
  roscore -p $port >"$dir/core$1.log" 2>&1 &
  core=$!
  within 30 rosparam list || { echo "FAIL: roscore did not start"; exit 1; }
}
says() { grep -q "$1" "$dir/launch$2.log"; }

start_core 1
roslaunch fedem_terramechanics sim.launch checkpoint_period:=1 >"$dir/launch1.log" 2>&1 &
launch=$!
within 60 timeout 5 rostopic echo -n 1 /fedem/wheel_state/header/stamp ||
  { echo "FAIL: no wheel_state"; cat "$dir/launch1.log"; exit 1; }

kill -INT "$core" && wait "$core" 2>/dev/null || true
core=""
within 15 says "does not answer; the simulation goes on" 1 ||
  { echo "FAIL: the master's loss was not reported"; cat "$dir/launch1.log"; exit 1; }
kill -0 "$launch" || { echo "FAIL: the simulator stopped with the master"; exit 1; }
echo "master_restart: the master stopped; the simulator goes on and says so"

start_core 2
within 15 says "a new ROS master answers" 1 ||
  { echo "FAIL: the new master was not reported"; cat "$dir/launch1.log"; exit 1; }
says "resume:=true (node.resume) to go on from the checkpoint just written (t = " 1 ||
  { echo "FAIL: no checkpoint named"; cat "$dir/launch1.log"; exit 1; }
echo "master_restart: a new master; the simulator says it is unknown there and writes its checkpoint"
kill -INT "$launch" && wait "$launch" 2>/dev/null || true
launch=""

roslaunch fedem_terramechanics sim.launch resume:=true >"$dir/launch2.log" 2>&1 &
launch=$!
within 60 says "fedem_sim: resumed from .*checkpoints/fedem/fedem_sim.bin at t = [1-9]" 2 ||
  { echo "FAIL: the relaunch did not resume"; cat "$dir/launch2.log"; exit 1; }
within 30 timeout 5 rostopic echo -n 1 /fedem/wheel_state/header/stamp ||
  { echo "FAIL: the resumed simulator publishes nothing"; exit 1; }
echo "master_restart: relaunched with resume:=true, it goes on from its checkpoint: $(grep -o 'resumed from .* at t = [0-9.]* s' "$dir/launch2.log")"
