#!/usr/bin/env bash
# The test command: installs what is missing, builds, and runs every test (gtest and rostest) through
# ctest, which fails when any test fails and ends with its summary line.
set -eo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
cd "$FEDEM_BUILD"
ctest --output-on-failure --timeout 900 "$@"
