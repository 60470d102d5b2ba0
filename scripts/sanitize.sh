#!/usr/bin/env bash
# The sanitizer jobs of CI (#19, docs/reliability.md), each in its own build folder:
#   sanitize.sh address   clang, -fsanitize=address,undefined,float-cast-overflow plus libFuzzer's
#                         coverage (build-sanitize/, or $SANITIZE_BUILD), assertions on: the unit and
#                         example tests, the fuzz regressions, and
#                         a short smoke of every fuzz harness (scripts/fuzz.sh smoke)
#   sanitize.sh thread    gcc, -fsanitize=thread (build-tsan/): the tests that run the index, the roll
#                         charts and the study on several threads
#   sanitize.sh           both
# A sanitizer report aborts the test that triggered it (-fno-sanitize-recover), so it fails.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
jobs=("$@")
asan_build=${SANITIZE_BUILD:-build-sanitize}  # another folder keeps a long fuzz run's harnesses untouched
if [ ${#jobs[@]} -eq 0 ]; then jobs=(address thread); fi

# Sanitizers find leaks and races in the libraries we call too; their known, harmless reports are listed in
# tests/sanitizers/ with why each is there.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:detect_stack_use_after_return=0:${ASAN_OPTIONS:-}"
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0:${LSAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:${TSAN_OPTIONS:-}"

for job in "${jobs[@]}"; do
  case "$job" in
    address)
      # Optimised, with line tables only: the stacks name file and line, and the build stays short. Without
      # NDEBUG: CGAL's preconditions (is_valid_polygon_mesh before every corefinement, ...) and Eigen's
      # asserts are checked too — what the release build takes on trust.
      CC=clang CXX=clang++ cmake -S . -B "$asan_build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only" \
        -DFLOODLINE_BUILD_FUZZERS=ON -DFLOODLINE_BUILD_BENCHMARKS=OFF -DFLOODLINE_BUILD_PYTHON=OFF >/dev/null
      cmake --build "$asan_build" -j 2
      # The unit and fuzz-regression tests, and the example goldens but the Ro-Ro's (the reference ship takes
      # 20 s a command under ASan; its regression runs in the main job): under 10 minutes on 2 cores. Not
      # cli.index_is_deterministic either: eight cargo-ship indexes, 23 s in the release build, 230–300 s
      # under ASan (it timed out once on a loaded machine); it tests the release binary's bit-identity, which
      # the main job runs, and the threads are TSan's job below. Nor two of the four WaveRollStudy cases:
      # each CTest case is its own process and builds the same wave study (1.5 s released, 100–130 s under
      # ASan, the cargo ship carved again); TheTableIs… and GrowthAtSmallAmplitude… keep the study and the
      # simulation under ASan, and the other two check numbers the main job checks on the release build.
      # IndexOfTheCargoShip.* likewise: two cargo-ship indexes compared (the screened GZ points); the same
      # code runs under ASan in Index.Screened* on a box ship. And Cli.IndexOfTheCargoShipIsBitIdentical…:
      # the cargo ship's index on one and two threads (42 s here), the release binary's bit-identity again;
      # the JSON it reads is the cargo examples' (example.cargo.index.json), which run here.
      (cd "$asan_build" && ctest --output-on-failure -j 2 -L 'unit|example|fuzz' \
        -E "${SANITIZE_EXCLUDE:-^package\\.|^example\\.ro-ro|^cli\\.index_is_deterministic$|^WaveRollStudy\\.(TheLinearTable|ParametricRoll)|^IndexOfTheCargoShip\\.|^Cli\\.IndexOfTheCargoShipIsBitIdenticalForOneAndTwoThreads$}")
      FLOODLINE_FUZZ_BUILD="$asan_build" scripts/fuzz.sh smoke
      ;;
    thread)
      # The parallel index (hull, compartments, regulations) and its one-versus-two-threads test: what runs
      # on several threads in every index.
      cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFLOODLINE_SANITIZE=thread \
        -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
        -DFLOODLINE_BUILD_BENCHMARKS=OFF -DFLOODLINE_BUILD_PYTHON=OFF >/dev/null
      cmake --build build-tsan -j 2 --target test_regulations
      (cd build-tsan && ctest --output-on-failure -j 2 -R "${TSAN_TESTS:-^Index\\.}")
      ;;
    *)
      echo "sanitize.sh: unknown job '$job' (address or thread)" >&2
      exit 2
      ;;
  esac
done
