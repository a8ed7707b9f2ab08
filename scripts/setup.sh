#!/usr/bin/env bash
# Installs the missing Debian packages (scripts/apt-packages.txt) and builds the package the way a
# ROS user does: in a catkin workspace whose src/ links to this repository, with catkin_make
# (Release, warnings on; incremental on re-runs); then sets up the ROS environment.
# Source it: `source scripts/setup.sh`. scripts/test.sh and scripts/run_demo.sh do.
#   FEDEM_WS=DIR          the workspace (default: one per clone under ~/.cache/fedem_terramechanics;
#                         outside the clone, since rosrun and roslaunch search a package's folder)
#   FEDEM_DOWNSTREAM=1    also build test/downstream/ (a package that uses this one, for the tests)
#   FEDEM_INSTALL=1       also install the workspace (catkin_make install, into $FEDEM_WS/install)
set -eo pipefail
FEDEM_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
FEDEM_WS=${FEDEM_WS:-${XDG_CACHE_HOME:-${HOME:-/tmp}/.cache}/fedem_terramechanics/ws-$(printf %s "$FEDEM_ROOT" | md5sum | cut -c1-8)}
# A python3 from pyenv/conda ahead of /usr/bin breaks catkin: Debian's comes first.
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH

# Installs the packages of scripts/apt-packages.txt that are missing: the main section, or with
# FEDEM_APT_SECTION=benchmark the benchmark-only section after its marker line.
missing=()
section=main
while read -r pkg; do
  [[ $pkg == "# --- benchmark only"* ]] && section=benchmark
  [[ -z $pkg || $pkg == \#* ]] && continue
  [[ $section == "${FEDEM_APT_SECTION:-main}" ]] || continue
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done < "$FEDEM_ROOT/scripts/apt-packages.txt"
if ((${#missing[@]})); then
  echo "setup: installing ${#missing[@]} missing packages: ${missing[*]}"
  if [[ $(id -u) != 0 ]]; then echo "setup: run as root to install them" >&2; exit 1; fi
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" > "$FEDEM_ROOT/.apt-install.log" 2>&1 ||
    { tail -30 "$FEDEM_ROOT/.apt-install.log"; exit 1; }
fi

# The workspace: src/ holds links to the packages it builds.
mkdir -p "$FEDEM_WS/src"
ln -sfn "$FEDEM_ROOT" "$FEDEM_WS/src/fedem_terramechanics"
if [[ ${FEDEM_DOWNSTREAM:-0} == 1 ]]; then
  ln -sfn "$FEDEM_ROOT/test/downstream/fedem_downstream_check" "$FEDEM_WS/src/fedem_downstream_check"
fi
# catkin caches the configure-time environment for ctest (catkin_generated/setup_cached.sh): the
# devel space's Python path must be in it, or rostests cannot import this package's messages.
export PYTHONPATH=$FEDEM_WS/devel/lib/python3/dist-packages${PYTHONPATH:+:$PYTHONPATH}
log=$FEDEM_WS/build.log
rm -f "$log".*  # this run's targets only (a failure's tail is the failed target's)
targets=(all tests)
[[ ${FEDEM_INSTALL:-0} == 1 ]] && targets+=(install)
build_status=0
for target in "${targets[@]}"; do
  catkin_make -C "$FEDEM_WS" -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 \
    -DCATKIN_ENABLE_TESTING=ON -j"$(nproc)" "$target" > "$log.$target" 2>&1 || { build_status=$?; break; }
done
cat "$log".* > "$log"
grep -E 'warning:|error:|Error|CMake (Warning|Error)' "$log" | grep -vE '^-- |byte-compiling is disabled' | head -40 || true
[[ $build_status == 0 ]] || { tail -40 "$log"; echo "setup: build failed (see $log)" >&2; exit 1; }

set +u
# shellcheck disable=SC1091
source "$FEDEM_WS/devel/setup.bash"
export ROS_IP=127.0.0.1
export ROS_HOME=${ROS_HOME:-$HOME/.ros}
mkdir -p "$ROS_HOME"
FEDEM_DATA=${FEDEM_DATA_DIR:-$ROS_HOME/fedem_terramechanics}
