#!/usr/bin/env bash
# Idempotent set-up for a fresh Debian 12 machine: installs the Debian packages winta needs
# (apt-get; as root or through sudo) and configures + builds a Release tree in ./build.
#   tools/setup.sh                    install + build the winta executable
#   WINTA_BUILD_ALL=1 tools/setup.sh  ... and every test and benchmark (tools/test.sh does this)
#   WINTA_SKIP_APT=1 tools/setup.sh   build only
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake pkg-config git
  libeigen3-dev libceres-dev libmujoco-dev libqhull-dev libembree-dev
  nlohmann-json3-dev libgtest-dev libbenchmark-dev libcli11-dev libpcg-cpp-dev
  python3 python3-matplotlib python3-numpy
  # headless Chromium renders report.html in the eval_report_html test (winta report's HTML page)
  chromium
  # reliability (issue 9): clang + libFuzzer runtime for tools/fuzz.sh (the `fuzz` preset), clang's
  # OpenMP (libomp-dev: the project's find_package(OpenMP) fails under clang without it), and
  # llvm-symbolizer for readable sanitizer stack traces (the `asan` preset builds with gcc)
  clang libclang-rt-dev libomp-dev llvm
  # MPI (-DWINTA_MPI=ON, mpirun): CI builds with it and runs cli_mpi_mc (tools/test.sh)
  libopenmpi-dev openmpi-bin
  # .ci/run compiles through ccache when present: a repeated CI run recompiles only what changed
  ccache
)

if [[ "${WINTA_SKIP_APT:-0}" != "1" ]]; then
  missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    SUDO=""
    if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
    echo "setup: installing ${missing[*]}"
    $SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -qq
    $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
  else
    echo "setup: all Debian packages present"
  fi
fi

BUILD_DIR=${WINTA_BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release ${WINTA_CMAKE_ARGS:-}
if [[ "${WINTA_BUILD_ALL:-0}" == "1" ]]; then
  cmake --build "$BUILD_DIR" -j"$(nproc)"
else
  cmake --build "$BUILD_DIR" -j"$(nproc)" --target winta
fi
echo "setup: built $BUILD_DIR/bin/winta"
