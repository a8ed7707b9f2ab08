#!/usr/bin/env bash
# The Wong-Reece regime map : the seed's wheel (r 0.16 m, b 0.15 m) on the three soil presets,
# loads 100 N ... 5.5 kN against slips 0 ... 0.95, sinkage allowed to the whole radius so that the map
# shows where the soil carries the load at all; the chart marks the node's max_sinkage_fraction (0.5).
#   scripts/wong_reece_regimes.sh   -> <data dir>/wong_reece_regimes.csv, .png (seconds)
set -eo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
OUT=${FEDEM_OUT:-$FEDEM_DATA}
mkdir -p "$OUT"
loads=$(/usr/bin/python3 -c "print(','.join(str(round(100 * 1.25 ** k)) for k in range(19)))")
slips=$(/usr/bin/python3 -c "print(','.join(str(round(0.05 * k, 2)) for k in range(20)))")
status=0
"$FEDEM_WS/devel/lib/fedem_terramechanics/wong_reece_table" --soil dry_sand,lete_sand,lunar_simulant \
  --radius 0.16 --width 0.15 --load "$loads" --slips "$slips" --max-fraction 1.0 \
  --csv "$OUT/wong_reece_regimes.csv" > "$OUT/wong_reece_regimes.txt" || status=$?
[[ $status == 0 || $status == 3 ]] || { cat "$OUT/wong_reece_regimes.txt"; exit $status; }  # 3: cells without an answer
/usr/bin/python3 "$FEDEM_ROOT/scripts/plot_wong_reece_regimes.py" "$OUT/wong_reece_regimes.csv" "$OUT/wong_reece_regimes.png"
