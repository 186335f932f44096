#!/usr/bin/env bash
# Regenerates results/ (the paper suite, issue 8) with ONE command:
#
#   tools/make_results.sh                      # 200 runs per scenario
#   RUNS=100 tools/make_results.sh             # 100 runs per scenario (the size of the committed results)
#   RUNS=50 tools/make_results.sh              # smaller preliminary version
#   WINTA=build-h11/bin/winta THREADS=2 OUT=out/paper tools/make_results.sh
#   tools/make_results.sh --tables-only        # only re-combine existing batches in $OUT
#
# Steps: (1) `winta mc` per paper scenario with a fixed master seed (the scenario's
# monte_carlo.master_seed, repeated below so that it is visible here) into $OUT/<scenario>
# (gitignored: runs.jsonl and series/ stay out of git); (2) the combined tables from the five
# summary.json files + runs.jsonl (Table II analog, Table III analog, ablation, convergence
# time and the "< 0.1 deg within 3 s" claim) into results/; (3) figures: evaluation/report/report.py
# on every batch dir, the PNGs copied to results/figures/<scenario>/, plus a convergence-time
# histogram. Run time on this 2-core machine: see results/README.md.
set -euo pipefail
cd "$(dirname "$0")/.."

WINTA="${WINTA:-build/bin/winta}"
RUNS="${RUNS:-200}"
THREADS="${THREADS:-2}"
OUT="${OUT:-out/paper}"
RESULTS="${RESULTS:-results}"
PY=/usr/bin/python3
SCENARIOS=(building02 street02 seq001 seq002 seq003)
declare -A SEED=([building02]=110201 [street02]=110202 [seq001]=110001 [seq002]=110002 [seq003]=110003)

tables_only=0
[[ "${1:-}" == "--tables-only" ]] && tables_only=1

mkdir -p "$OUT" "$RESULTS/figures"
if [[ $tables_only == 0 ]]; then
  [[ -x "$WINTA" ]] || { echo "make_results: $WINTA not built (set WINTA=...)" >&2; exit 2; }
  "$WINTA" validate scenarios/paper/*.json
  for s in "${SCENARIOS[@]}"; do
    t0=$(date +%s)
    # --resume makes an interrupted regeneration continue where it stopped (same seeds).
    if [[ -f "$OUT/$s/runs.jsonl" ]]; then mode=(--resume); else mode=(--force); fi
    "$WINTA" mc "scenarios/paper/$s.json" --runs "$RUNS" --threads "$THREADS" --seed "${SEED[$s]}" \
      --out "$OUT/$s" "${mode[@]}" --quiet
    echo "$s: $RUNS runs, seed ${SEED[$s]}, $(( $(date +%s) - t0 )) s wall" | tee -a "$OUT/timing.txt"
  done
fi

# figures from `winta report` / the standalone report script (optional: skipped if absent)
if [[ -f evaluation/report/report.py ]]; then
  for s in "${SCENARIOS[@]}"; do
    [[ -f "$OUT/$s/summary.json" ]] || continue
    $PY evaluation/report/report.py "$OUT/$s" --max-series-runs 4 > /dev/null 2>&1 || echo "report.py failed on $s" >&2
    if [[ -d "$OUT/$s/figures" ]]; then
      mkdir -p "$RESULTS/figures/$s"
      # a subset keeps results/ small (the full set stays in $OUT/<s>/figures)
      for fig in heading_error_vs_time trajectory dist_startup_heading_rmse_deg dist_recovery_heading_rmse_deg dist_convergence_time_s; do
        cp "$OUT/$s/figures/$fig.png" "$RESULTS/figures/$s/" 2>/dev/null || true
      done
    fi
  done
fi

# combined tables
$PY - "$OUT" "$RESULTS" "${SCENARIOS[@]}" <<'PY'
import json, math, os, statistics, sys

out_dir, res_dir, scen = sys.argv[1], sys.argv[2], sys.argv[3:]
LABEL = {"building02": "Building02", "street02": "Street02", "seq001": "Seq. 001", "seq002": "Seq. 002", "seq003": "Seq. 003"}
# winta's own names, the published programs as references (one source: evaluation/method_labels.json)
DISPLAY = {m["id"]: m["label"] for m in json.load(open("evaluation/method_labels.json"))["methods"]}
# paper numbers (WinTA-GIL.tex Tables II, III; ablation text: -30 % heading RMSE vs baseline)
PAPER_T2 = {"building02": [0.58, 0.51, 0.68, 0.48], "street02": [1.82, 2.96, 1.34, 0.79], "seq001": [1.89, 3.29, 0.98, 0.91],
            "seq002": [8.09, 2.65, 3.11, 1.88], "seq003": [1.82, 1.73, 1.16, 1.13]}
PAPER_T3 = {"gnss_only": (1.26, None), "lio_only": (0.19, 3.09), "gnss_ins": (0.18, 2.49), "baseline": (0.10, 0.59), "winta_gil": (0.06, 0.25)}

def load(s):
    p = os.path.join(out_dir, s, "summary.json")
    return json.load(open(p)) if os.path.exists(p) else None

def runs(s):
    p = os.path.join(out_dir, s, "runs.jsonl")
    return [json.loads(l) for l in open(p)] if os.path.exists(p) else []

def f(v, d=2):
    return "--" if v is None or (isinstance(v, float) and not math.isfinite(v)) else "%.*f" % (d, v)

def cell(S, m, k, d=2):
    st = (S or {}).get("methods", {}).get(m, {}).get(k)
    if not st or st.get("mean") is None:
        return "--", None
    ci = st.get("ci95") or [None, None]
    return "%s (%s) [%s, %s]" % (f(st["mean"], d), f(st["median"], d), f(ci[0], d), f(ci[1], d)), st["mean"]

def pval(S, m, k):
    if m == "baseline":
        return ""
    pj = (S or {}).get("paired", {}).get("baseline_vs_" + m, {}).get(k)
    if not pj or pj.get("wilcoxon_p") is None:
        return " p=--"
    # median_diff = median(baseline - method): > 0 means the method is better
    return " p=%.2g%s" % (pj["wilcoxon_p"], "" if pj.get("median_diff") is None else (" (%s)" % ("better" if pj["median_diff"] > 0 else ("worse" if pj["median_diff"] < 0 else "tie"))))

S = {s: load(s) for s in scen}
nruns = {s: (S[s] or {}).get("runs", {}).get("ok") for s in scen}
md = ["# Paper suite: combined tables", "",
      "Cells: mean (median) [95 % bootstrap CI of the mean]; p = two-sided paired Wilcoxon signed-rank p-value vs Baseline",
      "(better/worse = sign of the median paired difference). Runs per scenario (ok): " +
      ", ".join("%s %s" % (LABEL[s], nruns[s]) for s in scen), ""]

# Table II analog
cols = ["lio_only", "gnss_ins", "baseline", "winta_gil", "winta_gil_consistent"]
PAPER_COLS = 4  # the paper has no consistent variant
md += ["## Table II analog: startup-phase heading RMSE [deg] (`startup_heading_rmse_deg`)", "",
       "| Dataset | " + " | ".join(DISPLAY[c] for c in cols) + " | paper (Fast-LIO / KF-GINS / Baseline / WinTA-GIL) |",
       "|---|" + "---|" * (len(cols) + 1)]
avg = {c: [] for c in cols}
for s in scen:
    row = []
    for c in cols:
        txt, mean = cell(S[s], c, "startup_heading_rmse_deg")
        if mean is not None:
            avg[c].append(mean)
        row.append(txt + pval(S[s], c, "startup_heading_rmse_deg"))
    md.append("| %s | %s | %s |" % (LABEL[s], " | ".join(row), " / ".join(f(x) for x in PAPER_T2[s])))
md.append("| Average (of means) | %s | %s |" % (" | ".join(f(sum(v) / len(v)) if v else "--" for v in avg.values()),
                                              " / ".join(f(sum(PAPER_T2[s][i] for s in PAPER_T2) / 5) for i in range(PAPER_COLS))))
md.append("")

# the same methods where a window can act: the startup window's first N / rate seconds hold the
# prior's error for every method alike (evaluation/README.md, startup_acting)
md += ["## Startup heading RMSE where a window can act [deg] (`startup_acting_heading_rmse_deg`: onset + 10 s to onset + 30 s, cut at the outage)", "",
       "| Dataset | " + " | ".join(DISPLAY[c] for c in cols) + " |", "|---|" + "---|" * len(cols)]
for s in scen:
    md.append("| %s | %s |" % (LABEL[s], " | ".join(cell(S[s], c, "startup_acting_heading_rmse_deg", 3)[0] +
                                                   pval(S[s], c, "startup_acting_heading_rmse_deg") for c in cols)))
md.append("")

# divergence (evaluation.divergence) and WinTA-GIL's decisions per run
every = ["gnss_only", "lio_only", "gnss_ins", "baseline", "winta_gil", "winta_gil_consistent", "no_imu_comp", "no_quality_filter", "half_weight"]
md += ["## Diverged runs per method (kept in every statistic above) and WinTA-GIL windows injected per run", "",
       "| Dataset | " + " | ".join(DISPLAY[m] for m in every) + " | injected / windows per run (winta_gil; consistent) |",
       "|---|" + "---|" * (len(every) + 1)]
def per_run(s, m, k):
    st = (S[s] or {}).get("methods", {}).get(m, {}).get(k) or {}
    return st.get("mean")
for s in scen:
    dv = (S[s] or {}).get("diverged", {})
    inj = "; ".join("%s / %s" % (f(per_run(s, m, "winta_injections")), f(per_run(s, m, "winta_windows"))) for m in ["winta_gil", "winta_gil_consistent"])
    md.append("| %s | %s | %s |" % (LABEL[s], " | ".join(str(dv.get(m, "--")) for m in every), inj))
md.append("")

# Table III analog
t3 = ["gnss_only", "lio_only", "gnss_ins", "baseline", "winta_gil", "winta_gil_consistent"]
md += ["## Table III analog: Seq. 001 recovery windows (real outages): position and yaw RMSE", "",
       "| Method | position RMSE [m] (`recovery_position_rmse_m`) | yaw RMSE [deg] (`recovery_heading_rmse_deg`) | paper pos [m] | paper yaw [deg] |",
       "|---|---|---|---|---|"]
for m in t3:
    p, _ = cell(S.get("seq001"), m, "recovery_position_rmse_m", 3)
    y, _ = cell(S.get("seq001"), m, "recovery_heading_rmse_deg")
    pp, py = PAPER_T3.get(m, (None, None))
    md.append("| %s | %s%s | %s%s | %s | %s |" % (DISPLAY[m], p, pval(S.get("seq001"), m, "recovery_position_rmse_m"),
                                                y, pval(S.get("seq001"), m, "recovery_heading_rmse_deg") if y != "--" else "", f(pp), f(py)))
md.append("")

# ablation
ab = ["winta_gil", "baseline", "no_imu_comp", "no_quality_filter", "half_weight", "winta_gil_consistent"]
keys = [("recovery_heading_rmse_deg", "heading RMSE, recovery window [deg]"), ("heading_rmse_deg", "heading RMSE, whole run [deg]"),
        ("position_rmse_m", "position RMSE [m]")]
md += ["## Ablation: Building02, simulated 100 s GNSS outage", "",
       "| Configuration | " + " | ".join(k[1] for k in keys) + " |", "|---|" + "---|" * len(keys)]
for m in ab:
    md.append("| %s | %s |" % (DISPLAY[m], " | ".join(cell(S.get("building02"), m, k)[0] + pval(S.get("building02"), m, k) for k, _ in keys)))
b = (S.get("building02") or {}).get("methods", {})
try:
    red = 100.0 * (1.0 - b["winta_gil"]["recovery_heading_rmse_deg"]["mean"] / b["baseline"]["recovery_heading_rmse_deg"]["mean"])
    md += ["", "Recovery heading RMSE reduction WinTA-GIL vs Baseline: %.1f %% (paper: 30 %%)." % red]
except (KeyError, TypeError, ZeroDivisionError):
    pass
md.append("")

# convergence time after motion onset (metric convergence_time_s: first time the heading error
# stays below 0.1 deg; null = never) and the paper's "< 0.1 deg within three seconds" claim
md += ["## Convergence time after motion onset (heading error below 0.1 deg, `convergence_time_s`)", "",
       "Claim tested: \"heading error below 0.1 deg within three seconds after the onset of motion\". A run that never converges counts as > 3 s.", "",
       "| Dataset | Method | runs | converged | median [s] | p90 [s] | fraction <= 3 s |", "|---|---|---|---|---|---|---|"]
conv = {}
for s in scen:
    R = [r for r in runs(s) if r.get("status", "ok") == "ok"]
    for m in ["baseline", "winta_gil", "winta_gil_consistent", "gnss_ins"]:
        ts = [r.get("methods", {}).get(m, {}).get("convergence_time_s") for r in R]
        if not ts:
            continue
        ok = sorted(t for t in ts if isinstance(t, (int, float)))
        conv[(s, m)] = ts
        frac = sum(1 for t in ok if t <= 3.0) / len(ts)
        p90 = ok[min(len(ok) - 1, int(0.9 * len(ok)))] if ok else None
        md.append("| %s | %s | %d | %d | %s | %s | %.3f |" % (LABEL[s], DISPLAY[m], len(ts), len(ok), f(statistics.median(ok) if ok else None),
                                                          f(p90), frac))
md.append("")
open(os.path.join(res_dir, "tables.md"), "w").write("\n".join(md) + "\n")
json.dump({"summaries": {s: S[s] for s in scen if S[s]}, "convergence_time_s": {"%s/%s" % k: v for k, v in conv.items()}},
          open(os.path.join(res_dir, "combined.json"), "w"), indent=1)
for s in scen:
    if S[s]:
        json.dump(S[s], open(os.path.join(res_dir, "summary_%s.json" % s), "w"), indent=1)

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axs = plt.subplots(1, len(scen), figsize=(3.2 * len(scen), 3), sharey=True)
    for ax, s in zip(axs, scen):
        for m, c in [("baseline", "tab:orange"), ("winta_gil", "tab:blue")]:
            ts = [t if isinstance(t, (int, float)) else 60.0 for t in conv.get((s, m), [])]
            if ts:
                ax.hist([min(t, 60.0) for t in ts], bins=30, range=(0, 60), alpha=0.6, color=c, label=DISPLAY[m])
        ax.axvline(3.0, color="k", ls="--", lw=1)
        ax.set_title(LABEL[s]); ax.set_xlabel("t to < 0.1 deg [s] (60 = never)")
    axs[0].set_ylabel("runs"); axs[0].legend(fontsize=7)
    fig.tight_layout(); fig.savefig(os.path.join(res_dir, "figures", "convergence_time_hist.png"), dpi=110)
except Exception as e:  # figures are optional
    print("convergence figure skipped:", e, file=sys.stderr)
print("wrote", os.path.join(res_dir, "tables.md"))
PY
