#!/usr/bin/env bash
# Sensitivity study of issue 15: one-factor sweeps (and one 2-D grid) around the street02 analog,
# plus one global variance-based (Sobol/Saltelli) sweep over six factors, then the report.
#
#   tools/sensitivity.sh                 every factor, RUNS runs per point, then the report
#   tools/sensitivity.sh heading_prior imu_preset     only these factors (then the report)
#   tools/sensitivity.sh --list          the factors and what each sweeps
#
# Environment (defaults in brackets):
#   RUNS [12]          Monte-Carlo runs per sweep point (the same run seeds at every point)
#   SOBOL_POINTS [64]  budget of the Sobol sweep (N = SOBOL_POINTS / 8 base rows, N * 8 points;
#                      64 is a smoke test: stable indices want N >= 32, i.e. SOBOL_POINTS >= 256)
#   SOBOL_RUNS [RUNS]  runs per Sobol point (the indices use each point's mean; their bootstrap CIs
#                      resample the N base rows and do not include this Monte-Carlo noise)
#   THREADS [2]        threads over the runs of a point
#   SEED []            master seed (default: the scenario's monte_carlo.master_seed)
#   SCENARIO [scenarios/paper/street02.json]  another scenario runs the rows not tied to street02's
#                      street and outage (e.g. SCENARIO=scenarios/paper/seq003.json
#                      OUT=results/sensitivity/seq003; seq003 has no scheduled outage, so no
#                      recovery metric)
#   OUT [results/sensitivity]   one directory per factor: OUT/<factor>/ (a `winta sweep` dir)
#   WINTA [build/bin/winta]     PYTHON [/usr/bin/python3, which has numpy + matplotlib]
#   FORCE [0]          1: redo a factor whose sweep definition changed (e.g. another RUNS);
#                      otherwise an interrupted factor is resumed and a finished one kept
#   REPORT [1]         0: skip tools/sensitivity_report.py
#
# Every point of a factor is a batch with common random numbers: run i has the same seed at
# every level, so the report's paired differences (method A - method B per run) compare like
# with like. A factor that monte_carlo.vary draws (street02 draws the cruise speed) takes the
# sweep's value instead of the draw; the other draws stay as they were.
set -euo pipefail
cd "$(dirname "$0")/.."

RUNS=${RUNS:-12}
SOBOL_POINTS=${SOBOL_POINTS:-64}
SOBOL_RUNS=${SOBOL_RUNS:-$RUNS}
THREADS=${THREADS:-2}
SEED=${SEED:-}
SCENARIO=${SCENARIO:-scenarios/paper/street02.json}
OUT=${OUT:-results/sensitivity}
WINTA=${WINTA:-build/bin/winta}
PYTHON=${PYTHON:-/usr/bin/python3}
FORCE=${FORCE:-0}
REPORT=${REPORT:-1}
TUNNEL=scenarios/stress/tunnel_degenerate.json

# factor table: name | scenario | title | winta sweep arguments (params and --set), one line each.
# Runs that must last longer than street02's 110 s get a longer street and duration, the same at
# every level of the factor so that the levels stay comparable with each other.
# Ordered by what the conclusions rest on: the heading prior, the Baseline design, GNSS rate x N
# and outage length first, the Sobol row after the IMU grade, then the factors whose effect the
# earlier 8-run pass found small; a budget-cut run drops from the end.
FACTORS=(
  "heading_prior|$SCENARIO|initial heading error sigma [deg]|--param estimator.initial_heading_error_deg=1,5,20,60,120,180"
  "baseline_fusion|$SCENARIO|initial heading error sigma [deg] x Baseline LIO fusion|--param estimator.initial_heading_error_deg=5,60 --param estimator.baseline.lio_fusion=velocity,pose"
  "gnss_rate_window|$SCENARIO|GNSS rate [Hz] x window N [epochs]|--param gnss.rate_hz=1,5,10 --param estimator.winta.window_size=3,5,10,20"
  "outage_length|$SCENARIO|GNSS outage length [s] (380 s run on a 700 m street)|--param gnss.outages.0.duration_s=10,30,100,300 --set duration_s=380 --set world.street_length_m=700"
  "static_start|$SCENARIO|static start [s] (0: no standstill, gyro bias not removed)|--param route.static_start_s=0,5"
  "imu_preset|$SCENARIO|IMU grade (the EKF noise tuning stays the ADIS16465 one)|--param imu.preset=ideal,navigation,hg4930,adis16465,bmi088"
)
# The global analysis: six factors sampled jointly (Saltelli design on a Sobol sequence); ranges
# are uniform, lists are levels drawn with equal probability, integer keys draw integers. Its
# output is each point's mean over RUNS runs; first-order and total indices with bootstrap CIs
# are in sobol/sweep.json ("sobol" per method, "sobol_paired" for the paired differences).
SOBOL="sobol|$SCENARIO|Sobol/Saltelli over six factors (180 s run on a 400 m street)|--sample sobol --points $SOBOL_POINTS \
--param estimator.initial_heading_error_deg=1:180 --param gnss.rate_hz=1,5,10 --param estimator.winta.window_size=3:20 \
--param imu.preset=hg4930,adis16465,bmi088 --param gnss.outages.0.duration_s=10:100 --param lidar.range_sigma_m=0.01:0.1 \
--set duration_s=180 --set world.street_length_m=400"
FACTORS+=("$SOBOL")
FACTORS+=(
  "sigma0|$SCENARIO|sigma_0 of Eq. 12 [rad/m]|--param estimator.winta.sigma0_rad_per_m=0.05,0.2,1"
  "multipath_rate|$SCENARIO|multipath burst rate [1/min] (bursts flagged FIX)|--param gnss.multipath_rate_per_min=0,1,5"
  "range_noise|$SCENARIO|LiDAR range noise sigma [m]|--param lidar.range_sigma_m=0.01,0.05,0.2"
  "tunnel_range_noise|$TUNNEL|LiDAR range noise sigma [m] in a 300 m featureless tunnel (degenerate LIO)|--param lidar.range_sigma_m=0.02,0.05,0.1"
  "speed|$SCENARIO|cruise speed [m/s] (500 m street so the fastest run still drives for 110 s)|--param route.cruise_speed_mps=0.5,1.5,4 --set world.street_length_m=500"
  "gate_ratio|$SCENARIO|informativeness gate ratio of winta_gil_consistent (0 = gate off)|--param estimator.winta_consistent.informative_sigma_ratio=0,1,2"
)

field() { local IFS='|'; read -r -a f <<<"$1"; echo "${f[$2]}"; }

if [[ "${1:-}" == "--list" ]]; then
  for row in "${FACTORS[@]}"; do printf '%-20s %s\n    %s %s\n' "$(field "$row" 0)" "$(field "$row" 2)" "$(field "$row" 1)" "$(field "$row" 3)"; done
  exit 0
fi

wanted=("$@")
selected() {
  [[ ${#wanted[@]} -eq 0 ]] && return 0
  local w; for w in "${wanted[@]}"; do [[ "$w" == "$1" ]] && return 0; done
  return 1
}
for w in "${wanted[@]}"; do
  found=0; for row in "${FACTORS[@]}"; do [[ "$(field "$row" 0)" == "$w" ]] && found=1; done
  [[ $found == 1 ]] || { echo "sensitivity.sh: unknown factor '$w' (see --list)" >&2; exit 2; }
done
[[ -x "$WINTA" ]] || { echo "sensitivity.sh: $WINTA not found; build first (tools/setup.sh)" >&2; exit 1; }

mkdir -p "$OUT"
for row in "${FACTORS[@]}"; do
  name=$(field "$row" 0); scen=$(field "$row" 1); title=$(field "$row" 2); args=$(field "$row" 3)
  selected "$name" || continue
  # the outage, speed and Sobol rows lengthen street02's street and move its scheduled outage;
  # another scenario (e.g. SCENARIO=scenarios/paper/seq003.json OUT=results/sensitivity/seq003)
  # runs the rows that only set estimator, sensor and route-speed-free keys
  if [[ "$scen" == "$SCENARIO" && "$SCENARIO" != scenarios/paper/street02.json && \
        ( "$args" == *world.street_length_m* || "$args" == *gnss.outages.0* ) ]]; then
    echo "== $name: skipped (its settings are made for street02)"; continue
  fi
  dir="$OUT/$name"
  read -r -a argv <<<"$args"
  runs=$RUNS
  [[ "$name" == sobol ]] && runs=$SOBOL_RUNS
  cmd=("$WINTA" sweep "$scen" "${argv[@]}" --runs "$runs" --threads "$THREADS" --quiet --out "$dir")
  [[ -n "$SEED" ]] && cmd+=(--seed "$SEED")
  mode=()
  if [[ -f "$dir/sweep_def.json" ]]; then
    if [[ -f "$dir/sweep.json" && "$FORCE" != "1" ]] && "${cmd[@]}" --resume >/dev/null 2>"$dir.resume.log"; then
      rm -f "$dir.resume.log"; echo "== $name: up to date ($dir)"; continue
    fi
    mode=(--resume)
    [[ "$FORCE" == "1" ]] && mode=(--force)
  fi
  echo "== $name: $title"
  echo "   ${cmd[*]} ${mode[*]}"
  start=$(date +%s)
  # the sweep's per-point lines ("k/n (...): A done before, B run now") are kept in $dir.log for
  # the wall times below, and shown after the factor
  if ! "${cmd[@]}" "${mode[@]}" 2>"$dir.log"; then
    cat "$dir.log" >&2
    echo "sensitivity.sh: factor $name failed (a changed definition needs FORCE=1)" >&2
    exit 1
  fi
  end=$(date +%s)
  cat "$dir.log" >&2
  rm -f "$dir.resume.log"
  # what the report states per row: scenario file, title, the exact command, wall time
  # and the wall time of each point: a point ends when its summary.json is written; a point with
  # runs done before a resume was not timed here (null)
  "$PYTHON" - "$dir/factor.json" "$name" "$scen" "$title" "$((end - start))" "$THREADS" "$start" "${cmd[@]}" <<'EOF'
import json, os, re, sys
out, name, scen, title, wall, threads, start = sys.argv[1:8]
d = os.path.dirname(out)
pts = os.path.join(d, "points")
resumed = set()
for line in open(d + ".log", errors="replace"):
    m = re.search(r"sweep point (\d+)/\d+ .*: (\d+) done before", line)
    if m and int(m.group(2)) > 0:
        resumed.add(int(m.group(1)) - 1)
walls, prev = [], float(start)
for k in sorted((int(x) for x in os.listdir(pts) if x.isdigit())):
    t = os.path.getmtime(os.path.join(pts, str(k), "summary.json"))
    walls.append(None if k in resumed else round(t - prev, 1))
    prev = t
json.dump({"factor": name, "scenario_file": scen, "title": title, "wall_s": int(wall), "threads": int(threads),
           "point_wall_s": walls, "command": sys.argv[8:]}, open(out, "w"), indent=2)
EOF
  rm -f "$dir.log"
  echo "   $((end - start)) s"
done

if [[ "$REPORT" == "1" ]]; then
  "$PYTHON" tools/sensitivity_report.py "$OUT"
fi
