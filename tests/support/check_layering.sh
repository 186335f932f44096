#!/usr/bin/env bash
# The dependency rules of the architecture, checked on the sources:
#   estimator/ never includes sim/ (it must run on real logs and never see truth);
#   sim/ never includes estimator/;
#   evaluation/ includes neither sim/ nor estimator/ (only core types);
#   tools/core includes nothing of the other parts;
#   estimator/ never includes the truth types (core/truth.h);
#   tools/cli includes only tools/app (and itself): each command is argument parsing plus one app call.
set -u
cd "$(dirname "$0")/../.."
fail=0
check() {  # dir pattern message
  local hits
  hits=$(grep -rEn "#include \"($2)/" "$1" --include=*.h --include=*.cpp || true)
  if [[ -n "$hits" ]]; then
    echo "layering violation: $3"
    echo "$hits"
    fail=1
  fi
}
check estimator 'sim' "estimator/ must not include sim/"
check sim 'estimator|evaluation|app' "sim/ must not include estimator/, evaluation/ or app/"
check evaluation 'sim|estimator|app' "evaluation/ must only use core types"
check tools/core 'sim|estimator|evaluation|app|io' "tools/core must stay dependency-free"
check tools/io 'sim|estimator|evaluation|app' "tools/io must only use core types"
hits=$(grep -rEn '#include "core/truth\.h"' estimator --include=*.h --include=*.cpp || true)
if [[ -n "$hits" ]]; then
  echo "layering violation: estimator/ must not include the truth (core/truth.h)"
  echo "$hits"
  fail=1
fi
hits=$(grep -rEn '#include "' tools/cli --include=*.h --include=*.cpp | grep -vE '#include "(app|cli)/' || true)
if [[ -n "$hits" ]]; then
  echo "layering violation: tools/cli must include only app/ (and cli/)"
  echo "$hits"
  fail=1
fi
exit $fail
