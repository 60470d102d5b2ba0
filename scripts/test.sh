#!/usr/bin/env bash
# Installs what is missing, builds with warnings as errors, and runs every test (ctest; labels unit,
# example, regression, slow — slow ones are skipped unless FLOODLINE_SLOW=1).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
FLOODLINE_WERROR=ON scripts/build.sh
cd build
if [ "${FLOODLINE_SLOW:-0}" = "1" ]; then
  ctest --output-on-failure -j 2
else
  ctest --output-on-failure -j 2 -LE slow
fi
