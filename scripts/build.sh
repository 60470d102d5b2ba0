#!/usr/bin/env bash
# Configures and builds floodline in build/ (Ninja, Release, ccache when present, at most 2 jobs).
# FLOODLINE_WERROR=ON turns warnings into errors (CI does).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DFLOODLINE_WERROR="${FLOODLINE_WERROR:-OFF}" >/dev/null
cmake --build build -j 2
