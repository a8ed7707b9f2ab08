#!/usr/bin/env bash
# Builds the libFuzzer harnesses (test/fuzz: clang, AddressSanitizer, UndefinedBehaviorSanitizer) and
# runs each for SECONDS over its seed corpus: the package's configs, URDFs and meshes, a small bed,
# a rig state, and the inputs kept in test/fuzz/regressions/<harness>/ (each one a crash once found).
# A crash, a leak, an input slower than 10 s or over 2 GB fails, and names the input libFuzzer kept.
# Skipped (exit 77) where clang or libFuzzer is missing. Prints per harness the inputs tried.
# The fuzzer's random seed is FEDEM_FUZZ_SEED_VALUE (default 1, so that a run is repeatable; 0 draws
# one). Usage: check_fuzz.sh SOURCE_DIR BUILD_DIR SECONDS MAKE_BED
set -euo pipefail
src=$1 build=$2 seconds=$3 make_bed=$4
if ! command -v clang++ > /dev/null; then echo "SKIPPED: no clang++ (Debian: clang, libclang-rt-14-dev)"; exit 77; fi
mkdir -p "$build"
probe=$build/probe.cc
echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' > "$probe"
if ! clang++ -fsanitize=fuzzer,address "$probe" -o "$build/probe" 2> /dev/null; then
  echo "SKIPPED: clang++ cannot link libFuzzer (Debian: libclang-rt-14-dev)"; exit 77
fi
start=$(date +%s)
cmake -S "$src/test/fuzz" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE= > "$build/configure.log" 2>&1 ||
  { tail -20 "$build/configure.log"; exit 1; }
cmake --build "$build" -j "$(nproc)" > "$build/build.log" 2>&1 || { grep -m20 -B2 -A8 "error" "$build/build.log"; exit 1; }
echo "built the harnesses in $(($(date +%s) - start)) s"

# Seed corpora.
seed=$build/seeds
rm -rf "$seed" "$build/corpus" "$build/artifacts"
mkdir -p "$seed"/{scene,urdf,stl,particle_text,dem_state,rig_state,command,rosparam,save_path} "$build/artifacts"
cp "$src"/config/*.yaml "$src"/test/fixtures/config/*.yaml "$seed/scene/"
cp "$src"/urdf/*.urdf "$src"/test/fixtures/urdf/*.urdf "$seed/urdf/"
cp "$src"/urdf/meshes/*.stl "$seed/stl/"
printf '# x y z r\n0.01 0.02 0.03 0.005\n-1e-3 2.5e-2 0 6e-3\n' > "$seed/particle_text/two.xyzr"
"$make_bed" --box 0.03 0.03 0.03 --count 12 --max-time 0.005 --out "$build/seed.fedembed" \
  --xyzr "$seed/particle_text/bed.xyzr" > /dev/null 2>&1 || true
# A state file's payload is what follows its 28-byte header (magic, version, size, checksum).
tail -c +29 "$build/seed.fedembed" > "$seed/dem_state/bed"
FEDEM_FUZZ_WRITE_SEED=$seed/rig_state/settled "$build/fuzz_rig_state" -runs=0 > /dev/null 2>&1
# Commands: (w, v) pairs of doubles; parameters: each scene as the parameter server sends it (XML-RPC).
/usr/bin/python3 - "$seed" "$src"/config/*.yaml "$src"/test/fixtures/config/*.yaml <<'PY'
import os, struct, sys, xmlrpc.client, yaml
seed = sys.argv[1]
open(os.path.join(seed, "command", "drive"), "wb").write(struct.pack("<6d", 5.0, 0.35, 5.0, 0.5, -3.0, -0.2))
for name, text in (("plain", "fedem_state.bin"), ("folders", "runs/a/state.bin")):
    open(os.path.join(seed, "save_path", name), "w").write(text)
for path in sys.argv[2:]:
    try:
        tree = yaml.safe_load(open(path)) or {}
        xml = xmlrpc.client.dumps((tree,))
    except Exception:  # (a fixture that is meant not to load)
        continue
    value = xml[xml.index("<value>"):xml.rindex("</value>") + len("</value>")]
    open(os.path.join(seed, "rosparam", os.path.basename(path) + ".xml"), "w").write(value)
PY
bad=0
for h in scene urdf stl particle_text dem_state rig_state command rosparam save_path; do
  corpus=$build/corpus/$h
  mkdir -p "$corpus"
  cp "$seed/$h"/* "$corpus/"
  if [[ -d $src/test/fuzz/regressions/$h ]]; then cp "$src/test/fuzz/regressions/$h"/* "$corpus/"; fi
  log=$build/fuzz_$h.log
  set +e
  (cd "$build" && ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions="$src/test/fuzz/lsan.supp" \
    "./fuzz_$h" "$corpus" -seed="${FEDEM_FUZZ_SEED_VALUE:-1}" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 -artifact_prefix="$build/artifacts/$h-" > "$log" 2>&1)
  rc=$?
  set -e
  runs=$(awk '/stat::number_of_executed_units/ { print $2 }' "$log")
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1)
  if [[ $rc == 0 ]]; then
    echo "OK: fuzz_$h: ${runs:-?} inputs in $seconds s ($cov), corpus $(ls "$corpus" | wc -l) inputs"
  else
    echo "FAIL: fuzz_$h (exit $rc): $(ls "$build/artifacts/$h-"* 2> /dev/null | head -1)"
    grep -m1 -A25 "ERROR\|runtime error\|deadly signal\|timeout" "$log" || tail -30 "$log"
    bad=1
  fi
done
exit $bad
