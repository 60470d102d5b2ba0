#!/usr/bin/env bash
# Installs, from Debian's packages only, whatever floodline needs that is not yet installed.
# Idempotent: asks dpkg which packages are missing and installs just those (apt-get update once, only
# when something is missing). Run as root or with sudo available.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config
  libeigen3-dev        # small dense algebra: Newton steps, fits, monodromy matrices
  libcgal-dev          # mesh validation: closed, oriented, self-intersections (built-once geometry)
  libgmp-dev libmpfr-dev   # CGAL's exact number types
  libsuitesparse-dev   # sparse factorisations (flooding network)
  libboost-dev         # Boost.Odeint for adaptive roll integration, Boost.Container in the solver (header-only)
  libgtest-dev libgmock-dev   # unit and property tests
  libbenchmark-dev     # Google Benchmark binaries
  libyaml-cpp-dev      # ship files
  nlohmann-json3-dev   # --json output
  libcli11-dev         # command line parsing
  libnlopt-dev         # calibration (BOBYQA) and design-study optimisation (COBYLA, BOBYQA)
  libopenmpi-dev openmpi-bin   # design sweeps over many processes/machines (mpirun floodline study)
  libfmt-dev           # formatting of tables and messages
  libgsl-dev           # test-only oracle: Mathieu characteristic values
  clang libclang-rt-dev   # CI's sanitizer job: libFuzzer harnesses, ASan + UBSan (scripts/sanitize.sh)
  gnuplot-nox          # floodline report: every figure (svg terminal)
  fonts-dejavu-core    # the report's font, in the figures and the page
  chromium             # test-only: the report opened in a headless browser
  python3 python3-yaml # test-only: the weather criterion worked by hand (tests/regression)
  python3-dev pybind11-dev python3-pybind11   # the Python module (python/), built against /usr/bin/python3
  python3-numpy        # the Python module's arrays in and out
  python3-pytest python3-matplotlib python3-pandas   # test-only: the module's tests and its examples
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg -s "$p" >/dev/null 2>&1 || ! dpkg -s "$p" 2>/dev/null | grep -q '^Status: install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
