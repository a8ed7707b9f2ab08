#!/usr/bin/env bash
# DEM throughput benchmark, ours beside LIGGGHTS 3.8 (Debian's liggghts) on the same settled beds,
# contact model (Hertz with tangential history, E, nu, e, mu), time step and thread/process count.
# Usage: scripts/benchmark.sh [N ...]   (default: 10000 93024 spheres). Beds are made once and cached
# in $FEDEM_OUT (default: the data directory, $ROS_HOME/fedem_terramechanics)/bench_bed_N.xyzr (settling the 93k bed takes a few minutes). Measures; asserts nothing.
set -eo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
FEDEM_APT_SECTION=benchmark source "$(dirname "${BASH_SOURCE[0]}")/setup.sh" > /dev/null
OUT=${FEDEM_OUT:-$FEDEM_DATA}
mkdir -p "$OUT"
BENCH=$FEDEM_WS/devel/lib/fedem_terramechanics/dem_benchmark
STEPS=${STEPS:-500}
REPEATS=${REPEATS:-3}
sizes=("$@")
((${#sizes[@]})) || sizes=(10000 93024)
isa=$(grep -m1 -ow 'avx512f' /proc/cpuinfo || grep -m1 -ow 'avx2' /proc/cpuinfo || echo 'no AVX2')
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //') (family $(grep -m1 'cpu family' /proc/cpuinfo | cut -d: -f2 | tr -d ' '), $isa), $(free -g | awk '/Mem/{print $2}') GB"
# table best|median ROWS: ours against LIGGGHTS, each program's best or median round per thread count.
table() {
  sort -k1,1 -k2,2n -k3,3g "$2" | awk -v stat="$1" -v n="$n" '
    { k = $1 " " $2; c[k]++; v[k, c[k]] = $3 }
    END {
      for (k in c) {
        h = c[k]
        val[k] = (stat == "best") ? v[k, 1] : (h % 2 ? v[k, (h + 1) / 2] : 0.5 * (v[k, h / 2] + v[k, h / 2 + 1]))
      }
      printf "%8s %8s %10s %16s %18s %14s %16s\n", "threads", "spheres", "ours ns", "LIGGGHTS mesh ns",
             "LIGGGHTS mesh/ours", "LIGGGHTS planes", "planes / ours"
      for (t = 1; t <= 2; ++t) {
        o = val["ours " t]; m = val["liggghts_mesh " t]; p = val["liggghts_planes " t]
        printf "%8d %8d %10.1f %16.1f %18.2f %14.1f %16.2f\n", t, n, o, m, (o > 0 ? m / o : 0), p, (o > 0 ? p / o : 0)
      }
    }'
}
# ratios ROWS: LIGGGHTS (bin as mesh) over ours in the same round, per thread count: the rounds' lowest,
# median and highest (a slow minute slows both programs of a round alike, so these move less).
ratios() {
  awk '{ v[$1, $2, $4] = $3; if ($4 > rounds) rounds = $4 }
    END {
      printf "%8s %8s %8s %8s %8s\n", "threads", "rounds", "lowest", "median", "highest"
      for (t = 1; t <= 2; ++t) {
        h = 0
        for (r = 1; r <= rounds; ++r)
          if (((("ours", t, r) in v) && (("liggghts_mesh", t, r) in v)) && v["ours", t, r] > 0) q[++h] = v["liggghts_mesh", t, r] / v["ours", t, r]
        for (a = 1; a <= h; ++a) for (b = a + 1; b <= h; ++b) if (q[b] < q[a]) { x = q[a]; q[a] = q[b]; q[b] = x }
        med = h == 0 ? 0 : (h % 2 ? q[(h + 1) / 2] : 0.5 * (q[h / 2] + q[h / 2 + 1]))
        printf "%8d %8d %8.2f %8.2f %8.2f\n", t, h, (h ? q[1] : 0), med, (h ? q[h] : 0)
      }
    }' "$1"
}
for n in "${sizes[@]}"; do
  bed=$OUT/bench_bed_$n.xyzr data=$OUT/bench_bed_$n.data stl=$OUT/bench_bin_$n.stl
  if [[ ! -f $bed || ! -f $data ]]; then
    "$BENCH" --particles "$n" --steps 1 --threads 2 --write-bed "$bed" --liggghts-data "$data" > /dev/null
  fi
  if [[ ! -f $stl ]]; then "$BENCH" --bed "$bed" --steps 1 --threads 1 --bin-stl "$stl" > /dev/null; fi
  lx=$(awk '/xlo xhi/{print $2}' "$data") ly=$(awk '/ylo yhi/{print $2}' "$data")
  echo
  echo "== $n spheres: ours (threads 1, 2) and LIGGGHTS 3.8 (1, 2 MPI processes; the bin as our triangle mesh, and as primitive planes), interleaved, $REPEATS rounds =="
  rows=$OUT/bench_rows_$n.txt
  : > "$rows"
  for ((round = 1; round <= REPEATS; round++)); do
    # One process per thread count, as a run has (a 2-thread run after a 1-thread run in one process
    # reads slower: the first run's thread pool and memory layout stay).
    for t in 1 2; do
      ours=$("$BENCH" --bed "$bed" --steps "$STEPS" --threads $t)
      echo "$ours"
      awk -v r="$round" '$1 ~ /^[0-9]+$/ { print "ours", $1, $4, r }' <<< "$ours" >> "$rows"
    done
    for np in 1 2; do
      for walls in mesh planes; do
        log=$OUT/liggghts_${n}_np${np}_$walls.log
        # (no -screen none: LIGGGHTS 3.8 reading a mesh writes to the screen and crashes without one)
        (cd "$OUT" && mpirun --allow-run-as-root -np $np liggghts -in "$FEDEM_ROOT/tools/liggghts_bench.in" \
          -var bed "$data" -var lx "$lx" -var ly "$ly" -var walls "$walls" -var stl "$stl" -var steps "$STEPS" \
          -log "$log" > /dev/null 2>&1) || true
        loop=$(grep -h "Loop time of .* for $STEPS steps" "$log" 2>/dev/null | awk '{print $4}')
        if [[ -z $loop ]]; then echo "  LIGGGHTS run failed (np = $np, $walls), see $log"; continue; fi
        ns=$(awk -v t="$loop" -v n="$n" -v s="$STEPS" 'BEGIN { printf "%.1f", 1e9 * t / (n * s) }')
        echo "  LIGGGHTS, $np process(es), bin as $walls: $ns ns per particle-step"
        echo "liggghts_$walls $np $ns $round" >> "$rows"
      done
    done
  done
  echo "-- $n spheres, best of $REPEATS rounds (ns per particle-step; this VM varies from run to run) --"
  table best "$rows"
  echo "-- $n spheres, median of $REPEATS rounds (the same rounds) --"
  table median "$rows"
  echo "-- $n spheres, LIGGGHTS mesh / ours within each round (the two measured within a minute of each other) --"
  ratios "$rows"
done
