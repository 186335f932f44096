#!/usr/bin/env bash
# Mutation check of the statistical tests (not part of CI): each known way to break the science
# must make at least one paper_stats.py check fail. Configuration mutants go through --set;
# source mutants are applied to a copy of the tree, built in its own directory, and reverted.
#   tests/statistical/mutants.sh [build/bin/winta]        prints one table row per mutant
#   MUTANT_CHECKS="winta_helps golden" MUTANT_SOURCE=0 ... a subset of checks, no source mutants
set -uo pipefail
cd "$(dirname "$0")/../.."
WINTA=${1:-build/bin/winta}
PY=/usr/bin/python3
read -r -a CHECKS <<<"${MUTANT_CHECKS:-winta_helps winta_equal ablation golden nees}"
WORK=${WORK:-/tmp/winta_mutants}
mkdir -p "$WORK"

run_checks() {  # run_checks NAME WINTA [--set k=v]...: prints the failing checks
  local name=$1 bin=$2
  shift 2
  local failed=()
  for c in "${CHECKS[@]}"; do
    if ! $PY tests/statistical/paper_stats.py --winta "$bin" --check "$c" --work "$WORK/$name" "$@" \
        > "$WORK/$name.$c.log" 2>&1; then
      failed+=("$c")
    fi
  done
  if ((${#failed[@]})); then echo "| $name | caught | ${failed[*]} |"; else echo "| $name | NOT CAUGHT | - |"; fi
}

echo "| mutant | result | failing checks |"
echo "|---|---|---|"
run_checks none "$WINTA"  # the unmutated build: must print "NOT CAUGHT"
run_checks injection_disabled "$WINTA" --set estimator.winta.tau_sigma_m=1e-9
run_checks injection_weight_x0.001 "$WINTA" --set estimator.winta.injection_weight=0.001
run_checks imu_comp_off_in_full "$WINTA" --set estimator.winta.imu_compensation=false
run_checks lio_covariance_x100 "$WINTA" --set estimator.lio_velocity_sigma_mps=0.5 --set estimator.lio_velocity_use_covariance=false
run_checks gnss_sigma_x0.1 "$WINTA" --set estimator.sigma_scale_fix=0.1 --set estimator.gnss_sigma_floor_m=0.0005

# source mutants: a patched copy of the tree, built once each
source_mutant() {  # source_mutant NAME SED_EXPR FILE
  local name=$1 expr=$2 file=$3 dir="$WORK/src_$1"
  rm -rf "$dir" && mkdir -p "$dir" && git ls-files -z | xargs -0 cp --parents -t "$dir"
  sed -i "$expr" "$dir/$file"
  if cmp -s "$file" "$dir/$file"; then echo "| $name | mutation did not apply | - |"; return; fi
  (cd "$dir" && cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DWINTA_BUILD_TESTS=OFF > /dev/null &&
     cmake --build build -j2 --target winta > "$WORK/$name.build.log" 2>&1) || { echo "| $name | build failed | - |"; return; }
  run_checks "$name" "$dir/build/bin/winta"
}
[[ "${MUTANT_SOURCE:-1}" == "1" ]] || exit 0  # MUTANT_SOURCE=0: configuration mutants only
source_mutant ablation_mapping_swapped \
  's/if (id == MethodId::NoImuComp) wo.imu_compensation = false;/if (id == MethodId::HalfWeight) wo.imu_compensation = false;/; s/if (id == MethodId::HalfWeight) wo.injection_weight = 0.5;/if (id == MethodId::NoImuComp) wo.injection_weight = 0.5;/' \
  estimator/methods/fused_methods.cpp
source_mutant heading_prior_ignored \
  's/s.x0.q_n_b = quat_from_euler(roll, pitch, heading.yaw_rad);/s.x0.q_n_b = quat_from_euler(roll, pitch, 0.0);/' \
  estimator/ins/initialization.cpp
