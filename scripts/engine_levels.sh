#!/usr/bin/env bash
# The engine's builds (one per x86-64 level, CMakeLists.txt) side by side on the benchmark's bed:
# which build the loader picks on this CPU, and each build's ns per particle-step on 1 and 2 threads
# in interleaved rounds (best and median). The measurement behind which build the loader is given
# on a CPU that runs several. Measures; asserts nothing.
# Usage: scripts/engine_levels.sh [N]   (N spheres, default 93024; the bed benchmark.sh makes and caches)
#   ROUNDS=5 STEPS=300
set -eo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
n=${1:-93024}
rounds=${ROUNDS:-5} steps=${STEPS:-300}
bed=${FEDEM_OUT:-$FEDEM_DATA}/bench_bed_$n.xyzr
bench=$FEDEM_WS/devel/lib/fedem_terramechanics/dem_benchmark
mkdir -p "$(dirname "$bed")"
[[ -f $bed ]] || "$bench" --particles "$n" --steps 1 --threads 2 --write-bed "$bed" > /dev/null
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //') (family $(grep -m1 'cpu family' /proc/cpuinfo | cut -d: -f2 | tr -d ' '))"
echo "the loader's choice: $("$bench" --bed "$bed" --steps 1 --threads 1 2>/dev/null | awk '/^engine:/ { $1 = ""; print substr($0, 2) }')"
source "$FEDEM_ROOT/scripts/engine_env.sh"
mapfile -t levels < <(fedem_engine_levels)
rows=$(mktemp)
for ((r = 1; r <= rounds; r++)); do
  for level in "${levels[@]}"; do
    for t in 1 2; do
      FEDEM_ENGINE=$level "$bench" --bed "$bed" --steps "$steps" --threads "$t" 2> /dev/null |
        awk -v l="$level" '$1 ~ /^[0-9]+$/ { print l, $1, $4 }' >> "$rows"
    done
  done
done
echo "$n spheres, $steps steps, $rounds interleaved rounds: ns per particle-step, best / median"
sort -k1,1 -k2,2n -k3,3g "$rows" | awk '
  { k = $1 " " $2; c[k]++; v[k, c[k]] = $3; if (!(k in seen)) { seen[k] = 1; order[++m] = k } }
  END {
    printf "%-10s %8s %8s %8s\n", "build", "threads", "best", "median"
    for (q = 1; q <= m; ++q) {
      k = order[q]; h = c[k]; split(k, f, " ")
      med = h % 2 ? v[k, (h + 1) / 2] : 0.5 * (v[k, h / 2] + v[k, h / 2 + 1])
      printf "%-10s %8d %8.1f %8.1f\n", f[1], f[2], v[k, 1], med
    }
  }'
rm -f "$rows"
