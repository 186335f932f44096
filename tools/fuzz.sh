#!/usr/bin/env bash
# libFuzzer runs (issue 9): builds the `fuzz` preset (clang, -fsanitize=fuzzer,address,undefined,
# build-fuzz-all) and runs every fuzz target for SECONDS each (default 600).
#   tools/fuzz.sh [SECONDS] [TARGET ...]       e.g. tools/fuzz.sh 30   |   tools/fuzz.sh 600 tum pcd
# Targets: scenario_loader (the scenario files, as `winta validate` loads them) and the log readers
# kfgins_imu kfgins_gnss kfgins_nav rtklib_pos tum pcd time_tag real_log_csv.
# Seed corpora (read-only): tests/tools/io/fuzz/corpus/<target>/ (scenario_loader also gets every
# scenarios/**/*.json). New inputs go to build-fuzz-all/fuzz/corpus/<target>/, crashes to
# build-fuzz-all/fuzz/artifacts/<target>/, logs to build-fuzz-all/fuzz/<target>.log.
# Environment: WINTA_FUZZ_PARALLEL=N runs N targets at a time (default 1); WINTA_FUZZ_JOBS build
# jobs (default nproc); WINTA_FUZZ_BUILD_DIR another build tree; WINTA_FUZZ_NO_BUILD=1 skips the build;
# WINTA_FUZZ_CMAKE_ARGS extra configure arguments (e.g. a compiler launcher);
# WINTA_FUZZ_TIMEOUT seconds one input may take before it counts as a hang (default 30: every
# reader handles a 64 kB input in milliseconds, but a niced run on a loaded machine can stall
# for >10 s and report a false timeout).
# Exit status 1 when any target found a crash, leak, UB report, timeout or OOM.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
SECS="${1:-600}"
shift || true
BUILD="${WINTA_FUZZ_BUILD_DIR:-$ROOT/build-fuzz-all}"
ALL=(scenario_loader kfgins_imu kfgins_gnss kfgins_nav rtklib_pos tum pcd time_tag real_log_csv)
TARGETS=("$@")
[ ${#TARGETS[@]} -eq 0 ] && TARGETS=("${ALL[@]}")
PARALLEL="${WINTA_FUZZ_PARALLEL:-1}"

if [[ "${WINTA_FUZZ_NO_BUILD:-0}" != "1" ]]; then
  command -v clang++ >/dev/null || { echo "fuzz: clang++ not found (tools/setup.sh installs clang)" >&2; exit 2; }
  if [[ "$BUILD" == "$ROOT/build-fuzz-all" ]]; then
    cmake --preset fuzz ${WINTA_FUZZ_CMAKE_ARGS:-} >/dev/null
  else
    cmake -S "$ROOT" -B "$BUILD" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG" -DWINTA_FUZZ=ON -DWINTA_BUILD_BENCHMARKS=OFF ${WINTA_FUZZ_CMAKE_ARGS:-} >/dev/null
  fi
  cmake --build "$BUILD" -j"${WINTA_FUZZ_JOBS:-$(nproc)}" --target "${TARGETS[@]/#/fuzz_}"
fi

# One target: seeds, scratch corpus, artifacts, log; prints the exec count and the verdict.
run_one() {
  local t="$1"
  local seeds="$ROOT/tests/tools/io/fuzz/corpus/$t" work="$BUILD/fuzz/corpus/$t" art="$BUILD/fuzz/artifacts/$t/"
  local log="$BUILD/fuzz/$t.log" extra=()
  mkdir -p "$work" "$art"
  if [[ "$t" == "scenario_loader" ]]; then
    local scen="$BUILD/fuzz/corpus/scenario_loader_seeds"
    mkdir -p "$scen"
    find "$ROOT/scenarios" -name '*.json' -exec cp {} "$scen/" \;
    extra=("$scen" -dict="$ROOT/tests/tools/cli/fuzz/scenario.dict")
  fi
  local rc=0
  "$BUILD/fuzz/fuzz_$t" "$work" "$seeds" "${extra[@]}" -max_total_time="$SECS" -max_len=65536 -timeout="${WINTA_FUZZ_TIMEOUT:-30}" \
    -rss_limit_mb=2048 -artifact_prefix="$art" -print_final_stats=1 >"$log" 2>&1 || rc=$?
  local execs
  execs=$(grep -Eo "stat::number_of_executed_units: *[0-9]+" "$log" | grep -Eo "[0-9]+$" || echo "?")
  if [[ $rc -eq 0 ]]; then
    echo "fuzz_$t: ok, ${SECS}s, $execs execs, corpus $(find "$work" -type f | wc -l) files"
  else
    echo "fuzz_$t: FOUND A PROBLEM (exit $rc) after $execs execs; see $log and $art"
  fi
  return $rc
}

status=0
pids=()
names=()
for t in "${TARGETS[@]}"; do
  run_one "$t" &
  pids+=($!)
  names+=("$t")
  if ((${#pids[@]} >= PARALLEL)); then
    wait "${pids[0]}" || status=1
    pids=("${pids[@]:1}")
    names=("${names[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || status=1; done
exit $status
