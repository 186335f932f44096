#!/usr/bin/env bash
# Kept for old notes: the scenario-loader fuzz run is `tools/fuzz.sh [seconds] scenario_loader`.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../../.." && pwd)"
exec "$ROOT/tools/fuzz.sh" "${1:-60}" scenario_loader
