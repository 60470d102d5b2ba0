#!/usr/bin/env bash
# Records the golden outputs of tests/golden/commands.txt with the floodline binary given (default
# build/src/floodline): stdout in out/NAME.out, stderr in out/NAME.err, the exit status in out/NAME.rc.
# Run from anywhere; paths in commands.txt are relative to the repository root. Usage:
#   tests/golden/record.sh [FLOODLINE] [OUTDIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
exe=$(realpath "${1:-$root/build/src/floodline}")
out=$(realpath -m "${2:-$here/out}")
mkdir -p "$out"
cd "$root"
while IFS='|' read -r name args; do
  name=$(echo "$name" | xargs)
  [ -z "$name" ] || [ "${name:0:1}" = "#" ] && continue
  # shellcheck disable=SC2086
  set +e
  "$exe" $args >"$out/$name.out" 2>"$out/$name.err" </dev/null
  echo $? >"$out/$name.rc"
  set -e
done <"$here/commands.txt"
