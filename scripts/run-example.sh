#!/usr/bin/env bash
# The main job on the bundled example ship, from a fresh Debian machine: installs what is missing,
# builds, and prints for the box barge and the Wigley hull: the hydrostatic table, the intact condition and
# GZ curve, and every damage case of the ship file (flooded equilibrium, GZ summary).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
fl=build/src/floodline
for ship in examples/box-barge/ship.yaml examples/wigley/ship.yaml; do
  echo "=== $ship"
  $fl hydrostatics "$ship" --drafts 1:1:9
  echo
  $fl loadcase "$ship" --loadcase LC
  echo
  $fl gz "$ship" --loadcase LC --heel 0:5:80
  echo
  if grep -q '^damage_cases:' "$ship"; then
    $fl damage "$ship" --loadcase LC --all
    echo
  fi
done
ship=examples/cargo-ship/ship.yaml
echo "=== $ship: the full damage-stability run"
for lc in DS DP DL; do
  $fl loadcase "$ship" --loadcase $lc
  echo
done
$fl damage "$ship" --loadcase DS --all
echo
$fl index "$ship"
