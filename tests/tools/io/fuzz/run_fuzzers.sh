#!/usr/bin/env bash
# Kept for old notes: the fuzz runs moved to tools/fuzz.sh (the `fuzz` preset, build-fuzz-all).
#   tests/tools/io/fuzz/run_fuzzers.sh [seconds] [target ...]   ==   tools/fuzz.sh [seconds] [target ...]
# Without targets it runs the log readers only (the scenario loader needs the whole project).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../../.." && pwd)"
SECS="${1:-60}"
shift || true
[ $# -eq 0 ] && set -- kfgins_imu kfgins_gnss kfgins_nav rtklib_pos tum pcd time_tag real_log_csv
exec "$ROOT/tools/fuzz.sh" "$SECS" "$@"
