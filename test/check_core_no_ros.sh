#!/usr/bin/env bash
# The physics core must compile and link without ROS: no header it includes (directly or not) may
# come from a ROS package, and the built library may link no ROS library.
# Usage: check_core_no_ros.sh CXX SOURCE_DIR CORE_LIBRARY
set -euo pipefail
cxx=$1 src=$2 lib=$3
bad=0
for f in $(find "$src/src/core" -name "*.cc" | sort); do
  deps=$("$cxx" -std=c++17 -MM -DFEDEM_ENGINE_LEVEL=\"x86-64\" -I"$src/include" -I/usr/include/eigen3 "$f")
  if grep -qE '/(ros|roscpp|tf2|tf2_ros|std_msgs|geometry_msgs|sensor_msgs|urdf|xmlrpcpp|rosconsole)/' <<<"$deps"; then
    echo "FAIL: $f includes ROS headers:"; grep -oE '[^ ]*/(ros|roscpp|tf2|std_msgs|geometry_msgs|sensor_msgs|urdf)/[^ ]*' <<<"$deps"
    bad=1
  fi
done
if ldd "$lib" | grep -qiE 'libros|roscpp|librosconsole|libtf2|liburdf|libxmlrpcpp'; then
  echo "FAIL: $lib links ROS libraries:"; ldd "$lib" | grep -iE 'ros|tf2|urdf|xmlrpc'
  bad=1
fi
n=$(find "$src/src/core" -name "*.cc" | wc -l)
[[ $bad == 0 ]] && echo "OK: $n core sources and $(basename "$lib") are free of ROS"
exit $bad
