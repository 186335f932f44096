#!/usr/bin/python3
"""Unit tests of the report's Python parts against hand-made inputs with known answers:
report_paired (verdicts, sweep.json cells), report_decisions (events -> decisions, batch means),
report_page (Markdown escaping, self-contained HTML), report_io (labels from method_labels.json).

Usage: report_python_test.py   (cwd = source dir)
"""
import json
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.getcwd(), "evaluation", "report"))
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import report_decisions as rd  # noqa: E402
import report_io  # noqa: E402
import report_page  # noqa: E402
import report_paired as rp  # noqa: E402

failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)


def eq(a, b, msg):
    check(a == b, "%s: got %r, expected %r" % (msg, a, b))


# ---- report_paired: verdict from the CI, identical when every run equal, significance needs p too
eq(rp.verdict({"n": 6, "identical": 6, "ci": (0.0, 0.0), "p": 1.0, "mean_diff": 0.0}), "identical", "all equal")
eq(rp.verdict({"n": 1, "identical": 0, "ci": (math.nan, math.nan), "mean_diff": -1.0}), "n<2", "one run")
eq(rp.verdict({"n": 8, "identical": 2, "ci": (-0.3, -0.1), "p": 0.01, "mean_diff": -0.2}), "better", "CI below 0")
eq(rp.verdict({"n": 8, "identical": 0, "ci": (0.1, 0.3), "p": 0.01, "mean_diff": 0.2}), "worse", "CI above 0")
eq(rp.verdict({"n": 8, "identical": 0, "ci": (-0.1, 0.3), "p": 0.4, "mean_diff": 0.1}), "equal", "CI contains 0")
check(rp.significant({"n": 8, "identical": 0, "ci": (-0.3, -0.1), "p": 0.01}), "better with p 0.01: significant")
check(not rp.significant({"n": 4, "identical": 0, "ci": (-0.3, -0.1), "p": 0.125}),
      "better by the CI but p 0.125: not significant")
sweep = {"kind": "grid", "params": ["a"], "points": [
    {"index": 0, "params": {"a": 1}, "paired": {
        "winta_gil_vs_baseline": {"heading_rmse_deg": {"mean_diff": 0.0, "ci95": [0.0, 0.0], "wilcoxon_p": 1.0,
                                                       "n": 3, "identical": 3}},
        "baseline_vs_gnss_ins": {"heading_rmse_deg": {"mean_diff": -1.0, "ci95": [-2, -0.5], "n": 3}}}},
    {"index": 1, "params": {"a": 2}, "paired": {
        "winta_gil_vs_baseline": {"heading_rmse_deg": {"mean_diff": -0.5, "ci95": [-0.7, -0.2], "wilcoxon_p": 0.25,
                                                       "n": 3, "identical": 0},
                                  "convergence_time_s": {"mean_diff": 1.0, "ci95": [0.5, 2], "n": 3}}}}]}
cells = rp.sweep_cells(sweep)
eq(sorted(cells), [(("winta_gil", "baseline"), "heading_rmse_deg")], "only variant pairs and the heading/position metrics")
c = cells[(("winta_gil", "baseline"), "heading_rmse_deg")]
eq([rp.verdict(c[0]), rp.verdict(c[1])], ["identical", "better"], "verdicts from sweep.json")
with tempfile.TemporaryDirectory() as d:
    made = []
    from report_figures import save
    out = rp.sweep_figures(sweep, d, made, save)
    eq(made, ["paired_heatmap_heading_rmse_deg", "paired_verdicts"], "sweep figures")
    check("cannot go below 0.25" in out[0][1], "few-run caption: %s" % out[0][1])  # 2 / 2^3

# ---- report_decisions: every evaluated window is a trigger event with "accept"; refusals by reason
ev = [
    {"t_s": 10.0, "method": "winta_gil", "kind": "trigger", "values": {"state": 0}, "note": "state change"},
    {"t_s": 11.0, "method": "winta_gil", "kind": "trigger", "values": {"accept": 0, "state": 0},
     "note": "startup: reject not_moving"},
    {"t_s": 12.0, "method": "winta_gil", "kind": "trigger", "values": {"accept": 0}, "note": "periodic: reject lio_missing"},
    {"t_s": 13.0, "method": "winta_gil", "kind": "trigger", "values": {"accept": 1}, "note": "startup: accept"},
    {"t_s": 13.0, "method": "winta_gil", "kind": "heading_obs", "values": {"sigma_deg": 0.3, "filter_sigma_deg": 1.0}},
    {"t_s": 14.0, "method": "winta_gil", "kind": "trigger", "values": {"accept": 1}, "note": "periodic: accept"},
    {"t_s": 14.0, "method": "winta_gil", "kind": "reject", "values": {}, "note": "yaw_variation"},
    {"t_s": 15.0, "method": "winta_gil", "kind": "trigger", "values": {"accept": 1}, "note": "periodic: accept"},
    {"t_s": 15.0, "method": "winta_gil", "kind": "reject", "values": {}, "note": "align_failed: no convergence"},
    {"t_s": 15.0, "method": "baseline", "kind": "trigger", "values": {"accept": 1}, "note": "other method"},
]
d = rd.decisions_of(ev, "winta_gil")
eq(d["windows"], [11.0, 12.0, 13.0, 14.0, 15.0], "windows")
eq(d["injections"], [(13.0, 0.3, 1.0)], "injections")
eq({k: len(v) for k, v in d["refusals"].items()}, {"not_moving": 1, "lio_missing": 1, "yaw_variation": 1,
                                                   "align_failed": 1}, "refusals by reason")
eq(len(d["windows"]), len(d["injections"]) + sum(len(v) for v in d["refusals"].values()), "windows = injected + refused")
runs = [{"run": 0, "methods": {"winta_gil": {"winta_windows": 4, "winta_injections": 1, "winta_rejections_lio_missing": 3,
                                             "winta_rejections_not_moving": 0}, "baseline": {"heading_rmse_deg": 1}}},
        {"run": 1, "methods": {"winta_gil": {"winta_windows": 2, "winta_injections": 2, "winta_rejections_lio_missing": 0,
                                             "winta_rejections_not_moving": 0}}},
        {"run": 2, "methods": {"winta_gil": {"failed": 1, "winta_windows": 99}}}]
bc = rd.batch_counts(runs)
eq(list(bc), ["winta_gil"], "batch counts: WinTA methods only")
eq(bc["winta_gil"], {"runs": 2, "windows": 3.0, "injections": 1.5, "refusals": {"lio_missing": 1.5}},
   "batch means over the runs that did not fail, zero reasons left out")

# ---- report_page: Markdown cells escaped; HTML self-contained with the figure as a data URI
with tempfile.TemporaryDirectory() as d:
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(2, 2))
    ax.plot([0, 1], [0, 1])
    fig.savefig(os.path.join(d, "f.png"))
    blocks = [("h1", "T <x>"), ("table", ["a|b", "c"], [["1", "x|y"]]), ("fig", "f", "cap & more")]
    md = report_page.to_markdown(blocks)
    check("| a\\|b | c |" in md and "| 1 | x\\|y |" in md, "markdown escaping: %s" % md)
    check("![f](figures/f.png)" in md, "markdown figure link")
    html = report_page.to_html(blocks, d)
    check("<title>T &lt;x&gt;</title>" in html and "cap &amp; more" in html, "html escaping")
    check('src="data:image/png;base64,iVBOR' in html, "figure embedded as a PNG data URI")
    import re
    check("http" not in re.sub(r"data:image/png;base64,[A-Za-z0-9+/=]*", "", html), "html refers to a network address")
    check('<table class="sortable">' in html and "cellIndex" in html, "sortable table and its script")

# ---- report_io: a `winta run` directory is one series run; its lio.tum (LIO in its own frame) is no method
with tempfile.TemporaryDirectory() as d:
    line = "%g 0 0 0 0 0 0 1\n"
    for f in ("truth", "winta_gil", "lio"):
        open(os.path.join(d, f + ".tum"), "w").write("".join(line % t for t in range(5)))
    json.dump({"run": {"gnss_outages_s": [[1.0, None]], "motion_onset_s": 2.0},
               "methods": {"winta_gil": {"winta_windows": 1}}}, open(os.path.join(d, "metrics.json"), "w"))
    series, records = report_io.load_run_dir(d)
    eq(sorted(series[0].methods), ["winta_gil"], "run dir methods")
    eq((series[0].onset, series[0].outages), (2.0, [(1.0, math.inf)]), "run dir onset and outages from metrics.json")
    eq(records, [{"run": os.path.basename(d), "methods": {"winta_gil": {"winta_windows": 1}}}], "run dir record")

# ---- the series caption: plotted / saved / batch runs, and the option that gets all of them
from report_figures import series_caption  # noqa: E402
eq(series_caption(8, 8, 8), "All 8 runs of the batch have saved time series.", "all saved")
check("8 of the batch's 50 runs" in series_caption(8, 50, 8) and "monte_carlo.series_runs=50" in
      series_caption(8, 50, 8), "saved < batch: " + series_caption(8, 50, 8))
check("3 of the 8 saved series are plotted" in series_caption(3, 8, 8) and "--max-series-runs 8" in
      series_caption(3, 8, 8), "plotted < saved: " + series_caption(3, 8, 8))
eq(series_caption(1, None), "", "a single run has no batch to speak of")

# ---- report_nees: one figure per method with per-epoch values, none for a method without; the table
import report_nees  # noqa: E402
nees = {"period_s": 0.1, "level": 0.95, "runs": 4, "runs_without_series": 1, "methods": {
    "baseline": {"heading": {"dof": 1.0, "epochs": 3, "fraction_inside": 2 / 3, "fraction_above": 1 / 3,
                             "mean_over_epochs": 1.5, "n_runs": 4, "t_s": [0.0, 0.1, 0.2], "runs": [4, 4, 4],
                             "mean": [1.0, 0.9, 2.6], "lo": [0.25, 0.25, 0.25], "hi": [2.5, 2.5, 2.5]}},
    "gnss_only": {"position": {"dof": 3.0, "epochs": 0, "t_s": [], "runs": [], "mean": [], "lo": [], "hi": []}}}}
with tempfile.TemporaryDirectory() as d:
    made = []
    from report_figures import save
    caps = report_nees.fig_nees_epochs(nees, d, made, save)
    eq(made, ["nees_epochs_baseline"], "a per-epoch NEES figure for the method with epochs only")
    check(os.path.exists(os.path.join(d, "nees_epochs_baseline.png")), "per-epoch NEES png written")
    check("67 % of the epochs inside (33 % above" in caps[0][1], "caption states the fractions: " + caps[0][1])
table = report_nees.nees_table({"level": 0.95, "runs": 4, "runs_without_series": 1, "methods": {
    "baseline": {"heading": {"epochs": 3, "fraction_inside": 2 / 3, "fraction_above": 1 / 3}}}})
eq(table[1][2], [[report_io.name("baseline"), "67 % (33 % above), 3 epochs", "--"]], "per-epoch NEES table row")

# ---- report_io: labels and roles come from evaluation/method_labels.json
labels = json.load(open("evaluation/method_labels.json"))["methods"]
eq(len(labels), 9, "nine methods")
for m in labels:
    eq(report_io.name(m["id"]), m["label"], "label of " + m["id"])
eq([m for m in report_io.ORDER if report_io.is_ablation(m)], ["no_imu_comp", "no_quality_filter", "half_weight"],
   "ablations")
eq(len({report_io.color(m["id"]) for m in labels}), 9, "one distinct colour per method")

if failures:
    print("\n".join("FAIL: " + f for f in failures))
    sys.exit(1)
print("report python unit tests: all passed")
