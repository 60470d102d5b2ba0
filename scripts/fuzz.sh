#!/usr/bin/env bash
# Runs floodline's libFuzzer harnesses (tests/fuzz/fuzz_reader.cpp, one per reader), built in
# build-sanitize/ by scripts/sanitize.sh address (clang, ASan + UBSan + libFuzzer coverage).
#   fuzz.sh smoke                 every harness for FLOODLINE_FUZZ_SECONDS (default 15) seconds, two at a
#                                 time: CI
#   fuzz.sh long [RUNS]           every harness for RUNS executions (default 1000000): docs/reliability.md
#   fuzz.sh READER [ARGS...]      one harness (ship stl obj off ply offsets gm_table calibration study),
#                                 ARGS passed to libFuzzer (e.g. -max_total_time=600)
# Each harness starts from the seeds that fit it (examples/, tests/data/, tests/fuzz/seeds/) and keeps its
# growing corpus in build-sanitize/fuzz/corpus/READER/. A finding (crash, sanitizer report, an exception
# other than floodline::InputError, a leak, a timeout or running out of memory) is written to
# build-sanitize/fuzz/findings/READER/ and ends the run with a failure; once fixed, copy the input to
# tests/data/fuzz/READER/, where tests/io (and, in this build, fuzz.regressions.READER) read it again.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=${FLOODLINE_FUZZ_BUILD:-build-sanitize}
readers=(ship stl obj off ply offsets gm_table calibration study)
[ $# -ge 1 ] || { sed -n '2,14p' "$0"; exit 2; }

if [ ! -x "$build/tests/fuzz/fuzz_ship" ]; then
  echo "fuzz.sh: no harnesses in $build/ (run scripts/sanitize.sh address first)" >&2
  exit 2
fi
export ASAN_OPTIONS="detect_leaks=1:${ASAN_OPTIONS:-}"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0:${LSAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"

seeds() {  # READER -> files to start from
  case "$1" in
    ship) grep -l '^hull:' examples/*/ship.yaml tests/data/*/*.yaml ;;
    stl) ls tests/fuzz/seeds/*.stl ;;
    obj) ls tests/fuzz/seeds/*.obj ;;
    off) ls tests/fuzz/seeds/*.off ;;
    ply) ls tests/fuzz/seeds/*.ply ;;
    offsets) ls examples/cargo-ship/hull.csv ;;
    gm_table) ls tests/golden/out/*gm-table.csv.out tests/data/reference-study/table5_gm_damage.csv ;;
    calibration) ls examples/ro-ro/calibration.yaml ;;
    study) ls examples/cargo-ship/study.yaml tests/data/study/study.yaml ;;
  esac
  if [ -d "tests/data/fuzz/$1" ]; then find "tests/data/fuzz/$1" -type f; fi
}

run() {  # READER, libFuzzer arguments...
  local reader=$1; shift
  local corpus=$build/fuzz/corpus/$reader findings=$build/fuzz/findings/$reader
  mkdir -p "$corpus" "$findings"
  local s
  while read -r s; do cp -f "$s" "$corpus/seed-$(basename "$s")"; done < <(seeds "$reader")
  echo "== fuzz_$reader $*"
  # -rss_limit_mb: a reader that takes more than 2 GiB for an input of at most 64 KiB is a finding (item 7).
  "$build/tests/fuzz/fuzz_$reader" -max_len=65536 -rss_limit_mb=2048 -timeout=30 -print_final_stats=1 \
    -artifact_prefix="$findings/" "$@" "$corpus" 2>&1 | grep -E '^(==|Done|stat::number_of_executed_units|stat::peak_rss_mb|SUMMARY|artifact_prefix|Test unit written)|ERROR' | tail -n 20
  return "${PIPESTATUS[0]}"
}

status=0
case "$1" in
  smoke)
    # Two harnesses at a time, one per core of the CI machine (each libFuzzer run is one process on one
    # core); each one's lines are printed together, in the readers' order.
    logs=$(mktemp -d)
    for ((i = 0; i < ${#readers[@]}; i += 2)); do
      pair=("${readers[@]:i:2}")
      pids=()
      for r in "${pair[@]}"; do
        run "$r" -max_total_time="${FLOODLINE_FUZZ_SECONDS:-15}" >"$logs/$r" 2>&1 &
        pids+=("$!")
      done
      for k in "${!pair[@]}"; do
        wait "${pids[$k]}" || status=1
        cat "$logs/${pair[$k]}"
      done
    done
    rm -rf "$logs" ;;
  long)
    for r in "${readers[@]}"; do run "$r" -runs="${2:-1000000}" || status=1; done ;;
  *)
    reader=$1; shift
    printf '%s\n' "${readers[@]}" | grep -qx "$reader" || { echo "fuzz.sh: unknown reader '$reader'" >&2; exit 2; }
    run "$reader" "$@" || status=1 ;;
esac
exit $status
