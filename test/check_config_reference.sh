#!/usr/bin/env bash
# docs/configuration.md must be exactly what config_reference prints from the scene's schema; when
# it is not, the difference is shown and the file is regenerated with
#   rosrun fedem_terramechanics config_reference --out docs/configuration.md
set -euo pipefail
tool=$1 doc=$2
if diff -u "$doc" <("$tool"); then
  echo "OK: $doc is up to date with the schema"
else
  echo "FAIL: $doc is stale; regenerate it with: rosrun fedem_terramechanics config_reference --out docs/configuration.md"
  exit 1
fi
