#!/usr/bin/env bash
# Configures and builds floodline in build/ (Ninja, Release, ccache when present, at most 2 jobs).
# FLOODLINE_WERROR=ON turns warnings into errors (the test script sets it); when unset, the build keeps
# whatever the build folder was configured with, so switching between the two scripts does not rebuild.
set -euo pipefail
cd "$(dirname "$0")/.."
args=(-S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release)
if [ -n "${FLOODLINE_WERROR:-}" ]; then args+=("-DFLOODLINE_WERROR=${FLOODLINE_WERROR}"); fi
cmake "${args[@]}" >/dev/null
cmake --build build -j 2
