#!/bin/bash
# Byte-identity check for refactors that must not change any result (issue 19).
#   tests/support/output_identity.sh record WINTA_BINARY REF_DIR   -- write the reference outputs
#   tests/support/output_identity.sh check  WINTA_BINARY REF_DIR   -- re-run and diff -r against REF_DIR
# Run from the repository root. Covers winta run (default, paper/street02), mc (6 runs, 2 threads),
# mc shards + merge, sweep, export, validate --keys, and replay of every bundled replay file plus a
# KF-GINS + PCD replay of the export. Kept: every file and each command's stdout and exit code.
# Not kept: stderr (the mc/sweep progress line carries elapsed and ETA wall seconds). runs.jsonl is
# compared sorted (lines are appended as runs finish, in thread order).
set -u
MODE=$1; W=$(realpath "$2"); REF=$3
O=/tmp/winta_output_identity_work  # one fixed place: resolved descriptions and stdout carry absolute paths
rm -rf "$O"; mkdir -p "$O/stdout"
run() { local name=$1; shift; nice -n 10 "$W" "$@" > "$O/stdout/$name.txt" 2>/dev/null; echo "exit $?" >> "$O/stdout/$name.txt"; }
run run_default run scenarios/default.json --seed 7 --out "$O/run_default"
run run_street02 run scenarios/paper/street02.json --seed 11 --out "$O/run_street02"
run mc_default mc scenarios/default.json --runs 6 --threads 2 --out "$O/mc_default"
for f in scenarios/replay/*.json; do run "replay_$(basename "$f" .json)" replay "$f" --out "$O/replay_$(basename "$f" .json)"; done
S="--set estimator.initial_heading_error_deg=0 --set estimator.ekf.estimate_gnss_error=false"
run export_default export scenarios/default.json --seed 3 $S --out "$O/export"
/usr/bin/python3 - "$O" <<'PY'
import json, sys, os
o = sys.argv[1]
scen = json.load(open(os.path.join(o, "export", "scenario.resolved.json")))
veh = scen["vehicle"]
lever = [a - b for a, b in zip(veh["p_v_antenna_m"], veh["p_v_imu_m"])]
lever_l = [a - b for a, b in zip(veh["p_v_lidar_m"], veh["p_v_imu_m"])]
est = dict(scen["estimator"]); est["methods"] = ["gnss_ins", "lio_only", "baseline", "winta_gil"]
est.pop("initial_heading_error_deg", None)
d = {"name": "export_pcd",
     "source": {"format": "kfgins", "imu": "export/imu.txt", "gnss": "export/gnss.txt",
                "truth_nav": "export/truth.nav", "file_time_of_t0_s": 100000.0, "gps_week": 2300, "pcd_dir": "export/lidar"},
     "origin_lat_deg": scen["origin"]["lat_deg"], "origin_lon_deg": scen["origin"]["lon_deg"], "origin_h_m": scen["origin"]["h_m"],
     "mounting": {"p_b_antenna_m": lever, "p_b_lidar_m": lever_l, "rpy_lidar_deg": veh["rpy_v_lidar_deg"]},
     "initial_heading": {"source": "truth", "sigma_deg": 0.0}, "estimator": est,
     "gnss": {"outages": [{"start_s": 30.0, "duration_s": 10.0}]}}
json.dump(d, open(os.path.join(o, "replay_export_pcd.json"), "w"), indent=1)
PY
run replay_export_pcd replay "$O/replay_export_pcd.json" --out "$O/replay_export_pcd"
run validate_keys validate --keys
run mc_shard1 mc scenarios/default.json --runs 4 --threads 1 --shard 0/2 --set duration_s=40 --out "$O/mc_shard1"
run mc_shard2 mc scenarios/default.json --runs 4 --threads 1 --shard 1/2 --set duration_s=40 --out "$O/mc_shard2"
run merge merge "$O/mc_shard1" "$O/mc_shard2" --out "$O/merged"
run sweep sweep scenarios/default.json --param gnss.rate_hz=1,2 --runs 2 --threads 2 --set duration_s=40 --out "$O/sweep"
for f in $(find "$O" -name runs.jsonl); do sort "$f" > "$f.sorted" && rm "$f"; done
if [ "$MODE" = record ]; then rm -rf "$REF"; mv "$O" "$REF"; echo "recorded $(find "$REF" -type f | wc -l) files in $REF"; exit 0; fi
if diff -r "$REF" "$O" > "$O.diff"; then echo "BYTE-IDENTICAL ($(find "$REF" -type f | wc -l) files)"; else echo "DIFFER:"; head -40 "$O.diff"; exit 1; fi
