#!/usr/bin/env bash
# The main job, from a fresh Debian machine: installs what is missing, builds, and runs the reference Ro-Ro
# ship of the study (examples/ro-ro; docs/reproduction.md): the intact conditions LC1-LC8, every damage case
# D1-D22 (each in full for the deepest condition, and the GM table of all of them against Table 5), the SOLAS
# index with its per-case bookkeeping, the γ maxima (the study's Table 7), and the report (HTML, SVG, CSV).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
fl=build/src/floodline
ship=examples/ro-ro/ship.yaml
echo "=== $ship: intact conditions"
for lc in LC1 LC2 LC3 LC4 LC5 LC6 LC7 LC8; do
  $fl loadcase "$ship" --loadcase $lc
  echo
done
echo "=== every damage case at LC8 (lost buoyancy)"
$fl damage "$ship" --loadcase LC8 --all
echo
echo "=== GM after every damage case in every load case (added weight, as fitted to Table 5)"
$fl gm-table "$ship" --gm added_weight
echo
echo "=== residuals against Table 5"
$fl calibrate "$ship" examples/ro-ro/calibration.yaml --evaluate | tail -n 1
echo
echo "=== γ maxima per load case (Table 7: α = 3.783)"
$fl roll gamma "$ship" --alpha 3.783 --gm added_weight
echo
echo "=== the SOLAS II-1 Part B-1 index"
$fl index "$ship"
echo
$fl report "$ship" -o build/report-ro-ro --alpha 3.783 --gm added_weight
