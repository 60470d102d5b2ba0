#!/usr/bin/env bash
# The same index, byte for byte, however the process is launched (#19 item 14): thread counts, the ship
# path spelled absolute, relative or through "..", output to a file or a pipe, the program under another
# path (argv and the stack move), and glibc's allocator perturbed (heap addresses and contents move).
# Usage: determinism_test.sh FLOODLINE REPO_ROOT WORKDIR
set -euo pipefail
exe=$(realpath "$1"); root=$(realpath "$2"); work=$3
rm -rf "$work"; mkdir -p "$work/a/much/longer/folder/name/for/the/program"
cp "$exe" "$work/a/much/longer/folder/name/for/the/program/fl"
ship=examples/cargo-ship/ship.yaml
cd "$root"
"$exe" index "$ship" --json --threads 1 >"$work/reference.json"
runs=(
  "threads2:$exe index $ship --json --threads 2"
  "absolute:$exe index $root/$ship --json"
  "dotdot:$exe index ./examples/../$ship --json"
  "moved:$work/a/much/longer/folder/name/for/the/program/fl index $ship --json"
)
fail=0
check() {  # name, file
  if cmp -s "$work/reference.json" "$2"; then echo "same: $1"; else echo "DIFFERENT: $1"; fail=1; fi
}
for r in "${runs[@]}"; do
  name=${r%%:*}; cmd=${r#*:}
  # shellcheck disable=SC2086
  $cmd >"$work/$name.json"
  check "$name" "$work/$name.json"
done
"$exe" index "$ship" --json | cat >"$work/pipe.json"; check pipe "$work/pipe.json"
GLIBC_TUNABLES=glibc.malloc.perturb=85:glibc.malloc.mmap_threshold=4096 "$exe" index "$ship" --json \
  >"$work/perturbed.json"
check perturbed "$work/perturbed.json"
(cd "$work" && "$exe" index "$root/$ship" --json >"$work/elsewhere.json"); check elsewhere "$work/elsewhere.json"
exit $fail
