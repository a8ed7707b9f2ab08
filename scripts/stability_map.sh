#!/usr/bin/env bash
# The DEM stability map : time step against Young's modulus at three particle sizes, each cell
# run until a fixed time or until a guard trips, with the Rayleigh and Hertz limits and the seed's point.
#   scripts/stability_map.sh      -> <data dir>/stability_map.csv, .png (about 2 minutes)
# Extra arguments go to the tool (e.g. --youngs 1e7,1e8 --dt 1e-6,1e-5).
set -eo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
OUT=${FEDEM_OUT:-$FEDEM_DATA}
mkdir -p "$OUT"
"$FEDEM_WS/devel/lib/fedem_terramechanics/stability_map" --radius 0.0005,0.0015,0.005 \
  --csv "$OUT/stability_map.csv" "$@"
/usr/bin/python3 "$FEDEM_ROOT/scripts/plot_stability_map.py" "$OUT/stability_map.csv" "$OUT/stability_map.png"
