#!/usr/bin/env bash
# Runs the whole test suite (labels unit, integration, statistical) on a fresh Debian 12
# machine: installs what is missing, builds, then ctest. Extra arguments go to ctest, e.g.
#   tools/test.sh -L unit
# With CI=true: warnings are errors, MPI is built (so cli_mpi_mc runs), and a skipped test fails the
# suite unless its name matches WINTA_CI_ALLOWED_SKIPS (an extended regex; default: the opt-in LIO
# long-route benchmark, which needs LIO_SIM_LONG).
set -euo pipefail
cd "$(dirname "$0")/.."
ci=0
if [[ "${CI:-}" == "true" ]]; then
  ci=1
  export WINTA_CMAKE_ARGS="${WINTA_CMAKE_ARGS:-} -DWINTA_WERROR=ON -DWINTA_MPI=ON"
fi
WINTA_BUILD_ALL=1 tools/setup.sh
BUILD_DIR=${WINTA_BUILD_DIR:-build}
log="$BUILD_DIR/ctest-output.log"
ctest --test-dir "$BUILD_DIR" --output-on-failure -j"$(nproc)" "$@" 2>&1 | tee "$log"
if ((ci)); then
  # ctest lists them as "<n> - <name> (Skipped)" under "The following tests did not run:"
  allowed=${WINTA_CI_ALLOWED_SKIPS:-'^LioSimBench\.LongRoutePrintsDrift$'}
  skipped=$(sed -nE 's/^[[:space:]]*[0-9]+ - (.*) \(Skipped\)$/\1/p' "$log" | { grep -Ev "$allowed" || true; })
  if [[ -n "$skipped" ]]; then
    echo "test: CI=true and these tests were skipped (a skip is not a pass in CI):" >&2
    echo "$skipped" | sed 's/^/  /' >&2
    exit 1
  fi
fi
