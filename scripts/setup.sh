#!/usr/bin/env bash
# Installs the missing Debian packages (scripts/apt-packages.txt), configures and builds the package
# into _build/ (Release, warnings on; incremental on re-runs) and sets up the ROS environment.
# Source it: `source scripts/setup.sh`. scripts/test.sh and scripts/run_demo.sh do.
set -eo pipefail
FEDEM_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
FEDEM_BUILD=$FEDEM_ROOT/_build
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

# catkin caches the configure-time environment for ctest (catkin_generated/setup_cached.sh): the
# devel space's Python path must be in it, or rostests cannot import this package's messages.
export PYTHONPATH=$FEDEM_BUILD/devel/lib/python3/dist-packages${PYTHONPATH:+:$PYTHONPATH}
if [[ ! -f $FEDEM_BUILD/CMakeCache.txt ]] || ! grep -q "devel/lib/python3/dist-packages" \
    "$FEDEM_BUILD/catkin_generated/setup_cached.sh" 2>/dev/null; then
  cmake -S "$FEDEM_ROOT" -B "$FEDEM_BUILD" -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 \
    -DCATKIN_ENABLE_TESTING=ON > "$FEDEM_BUILD.configure.log" 2>&1 || { cat "$FEDEM_BUILD.configure.log"; exit 1; }
fi
build_status=0
cmake --build "$FEDEM_BUILD" -j"$(nproc)" --target all tests -- --no-print-directory > "$FEDEM_BUILD.build.log" 2>&1 ||
  build_status=$?
grep -vE '^\[ *[0-9]+%\] (Built target|Generating|Building|Linking)|^-- |^Scanning|^Consolidate' "$FEDEM_BUILD.build.log" || true
[[ $build_status == 0 ]] || { echo "setup: build failed (see $FEDEM_BUILD.build.log)" >&2; exit 1; }

set +u
# shellcheck disable=SC1091
source "$FEDEM_BUILD/devel/setup.bash"
export ROS_IP=127.0.0.1
export ROS_HOME=$FEDEM_BUILD/ros_home
mkdir -p "$ROS_HOME"
