#!/usr/bin/env bash
# Every executable's exit codes, one convention: --help is done (0); an unknown option, a missing or
# malformed value is bad input (1) with a message naming the option. (Exit 2, a diverged run, is
# checked by the tools' and the node's own tests.)
set -uo pipefail
bin=$1
fail=0
for tool in make_bed bed_study angle_of_repose stability_map wong_reece_table bevameter dem_benchmark \
            config_reference rover_coupling rover_drive; do
  exe=$bin/$tool
  [[ -x $exe ]] || { echo "FAIL: $exe missing"; fail=1; continue; }
  "$exe" --help > /dev/null 2>&1
  code=$?
  [[ $code == 0 ]] || { echo "FAIL: $tool --help exited $code"; fail=1; }
  err=$("$exe" --no-such-option 2>&1)
  code=$?
  [[ $code == 1 && $err == *"--no-such-option"* ]] ||
    { echo "FAIL: $tool --no-such-option exited $code: $err"; fail=1; }
done
for bad in "make_bed --count x" "wong_reece_table --radius" "stability_map --dt 1e-6,-1" \
           "dem_benchmark --threads 0" "bevameter --plates 0.1,abc" "rover_coupling --periods 1e-3,-2" \
           "rover_drive --speed abc"; do
  read -r tool opt _ <<<"$bad"
  err=$("$bin/"$bad 2>&1)
  code=$?
  [[ $code == 1 && $err == *"$opt"* ]] || { echo "FAIL: '$bad' exited $code: $err"; fail=1; }
done
[[ $fail == 0 ]] && echo "OK: every tool exits 0 for --help and 1, naming the option, for bad input"
exit $fail
