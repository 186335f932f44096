#!/usr/bin/env bash
# Mutation check of the statistical tests (not part of CI): each known way to break the science
# must make at least one paper_stats.py check fail. Configuration mutants go through --set;
# source mutants are a sed edit of a copy of the tree (the checkout itself is never changed),
# built in their own directory: no mutant switch exists in the production code or its defaults.
#   tests/statistical/mutants.sh [build/bin/winta]        prints one table row per mutant
#   MUTANT_CHECKS="winta_helps golden" MUTANT_SOURCE=0 ... a subset of checks, no source mutants
#   MUTANT_ONLY="gnss_sigma_x0.1 heading_prior_ignored"   only these mutants (and the unmutated run)
#   MUTANT_CMAKE_ARGS="..."  configure arguments of the mutated copies (default: Release + ccache
#                            when installed; the copies live under build-mutants/ in the checkout,
#                            so with ccache's base_dir every unmutated file is a cache hit)
# Exit 1 if the unmutated build fails a check or a mutant is not caught.
set -uo pipefail
cd "$(dirname "$0")/../.."
WINTA=${1:-build/bin/winta}
PY=/usr/bin/python3
read -r -a CHECKS <<<"${MUTANT_CHECKS:-winta_helps winta_equal ablation golden nees}"
WORK=${WORK:-$PWD/build-mutants}
mkdir -p "$WORK"
status=0
wanted() { [[ -z "${MUTANT_ONLY:-}" || " $MUTANT_ONLY " == *" $1 "* || "$1" == none ]]; }

run_checks() {  # run_checks NAME WINTA [--set k=v]...: prints the failing checks
  local name=$1 bin=$2
  shift 2
  wanted "$name" || return 0
  local failed=() t0=$SECONDS
  rm -rf "${WORK:?}/$name"  # --reuse-batch shares a batch between checks of this mutant only
  for c in "${CHECKS[@]}"; do
    if ! $PY tests/statistical/paper_stats.py --winta "$bin" --check "$c" --work "$WORK/$name" --reuse-batch "$@" \
        > "$WORK/$name.$c.log" 2>&1; then
      failed+=("$c")
    fi
  done
  local verdict="NOT CAUGHT"
  ((${#failed[@]})) && verdict=caught
  [[ "$name" == none ]] && verdict=$([[ ${#failed[@]} -eq 0 ]] && echo "passes all ${#CHECKS[@]}" || echo "UNMUTATED BUILD FAILS")
  [[ "$verdict" == "NOT CAUGHT" || "$verdict" == "UNMUTATED BUILD FAILS" ]] && status=1
  echo "| $name | $verdict | ${failed[*]:--} | $((SECONDS - t0)) s |"
}

echo "| mutant | result | failing checks | wall |"
echo "|---|---|---|---|"
run_checks none "$WINTA"  # the unmutated build: must print "NOT CAUGHT"
run_checks injection_disabled "$WINTA" --set estimator.winta.tau_sigma_m=1e-9
run_checks injection_weight_x0.001 "$WINTA" --set estimator.winta.injection_weight=0.001
run_checks imu_comp_off_in_full "$WINTA" --set estimator.winta.imu_compensation=false
# the LIO velocity update's covariance fixed at (0.5 m/s)^2 per axis: 100x the default floor
# (0.05 m/s), and the LIO's own covariance ignored
run_checks lio_covariance_x100 "$WINTA" --set estimator.lio_velocity_sigma_mps=0.5 --set estimator.lio_velocity_use_covariance=false
# the GNSS position sigma the filters use x 0.1 for every solution status, floor included
run_checks gnss_sigma_x0.1 "$WINTA" --set estimator.sigma_scale_fix=0.1 --set estimator.sigma_scale_float=0.1 \
  --set estimator.sigma_scale_dgps=0.1 --set estimator.sigma_scale_single=0.1 --set estimator.gnss_sigma_floor_m=0.0005

# source mutants: a patched copy of the tree, built once each
source_mutant() {  # source_mutant NAME SED_EXPR FILE
  local name=$1 expr=$2 file=$3 dir="$WORK/src_$1"
  wanted "$name" || return 0
  rm -rf "$dir" && mkdir -p "$dir" && git ls-files -z | xargs -0 cp --parents -t "$dir"
  sed -i "$expr" "$dir/$file"
  if cmp -s "$file" "$dir/$file"; then echo "| $name | mutation did not apply | - | - |"; status=1; return; fi
  local args=${MUTANT_CMAKE_ARGS:--DCMAKE_BUILD_TYPE=Release}
  if [[ -z "${MUTANT_CMAKE_ARGS:-}" ]] && command -v ccache >/dev/null; then
    args+=" -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache"
  fi
  # shellcheck disable=SC2086
  (cd "$dir" && cmake -S . -B build $args -DWINTA_BUILD_TESTS=OFF -DWINTA_BUILD_BENCHMARKS=OFF > "$WORK/$name.build.log" 2>&1 &&
     nice -n 5 cmake --build build -j2 --target winta >> "$WORK/$name.build.log" 2>&1) ||
    { echo "| $name | build failed | - | - |"; status=1; return; }
  run_checks "$name" "$dir/build/bin/winta"
}
[[ "${MUTANT_SOURCE:-1}" == "1" ]] || exit $status  # MUTANT_SOURCE=0: configuration mutants only
source_mutant ablation_mapping_swapped \
  's/if (id == MethodId::NoImuComp) wo.imu_compensation = false;/if (id == MethodId::HalfWeight) wo.imu_compensation = false;/; s/if (id == MethodId::HalfWeight) wo.injection_weight = 0.5;/if (id == MethodId::NoImuComp) wo.injection_weight = 0.5;/' \
  estimator/methods/fused_methods.cpp
source_mutant heading_prior_ignored \
  's/s.x0.q_n_b = quat_from_euler(roll, pitch, heading.yaw_rad);/s.x0.q_n_b = quat_from_euler(roll, pitch, 0.0);/' \
  estimator/ins/initialization.cpp
exit $status
