#!/usr/bin/python3
"""Headless figures and a Markdown page for one winta results directory.

Usage:  /usr/bin/python3 evaluation/report/report.py DIR [--max-series-runs N]

Reads (every input is optional; a missing or broken one only drops its figure):
  DIR/summary.json            summarize_batch() output (methods.<m>.<metric> -> {mean, ...})
  DIR/runs.jsonl              one RunRecord per line (methods.<m>.<metric> -> value | null)
  DIR/series/<run>/truth.tum  TUM "t x y z qx qy qz qw": x y z = IMU position in n (NED) [m],
                              q = q_n_b (Hamilton, body FRD -> NED); extra columns ignored
  DIR/series/<run>/<method>.tum   the same for each method (ov_eval covariance columns allowed)
  DIR/series/<run>/gnss.jsonl one epoch per line: {"t_s": .., "p_n_m": [n, e, d], "status": "fix"}
                              (status as core/gnss_sample.h to_string: none/single/dgps/float/fix)
  DIR/series/<run>/meta.json  optional {"motion_onset_s": .., "gnss_outages_s": [[a, b], ..],
                              "position_only": ["gnss_only", ..]}
  DIR/sweep.json              make_sweep_json() output (grid or sampled with "sobol")
  DIR/series/<run>/events.jsonl  optional: every method's events (WinTA-GIL's windows, refusals, injections)
  DIR/nees_epochs.json        per-epoch NEES over the runs per method (nees_epochs_json(), `winta mc`)
Writes DIR/figures/*.png + *.svg, DIR/report.md linking them and DIR/report.html (self-contained:
figures embedded, tables sortable, no network).
Figures: report_figures.py, report_decisions.py (WinTA-GIL's decisions), report_paired.py (sweep
paired differences), report_nees.py (per-epoch NEES); page: report_page.py; input readers and
method labels: report_io.py.
"""
import argparse
import math
import os
import sys
import traceback

import matplotlib

matplotlib.use("Agg")

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from report_decisions import batch_counts, counts_table, fig_batch_counts, fig_timeline, representative  # noqa: E402
from report_figures import fig_distributions, fig_error_vs_time, fig_sweep, fig_trajectory, save  # noqa: E402
from report_io import HEADLINE, load_json, load_run_dir, load_runs, load_series, method_order, name, warn  # noqa: E402
from report_nees import fig_nees_epochs, nees_table  # noqa: E402
from report_page import to_html, to_markdown  # noqa: E402
from report_paired import sweep_figures  # noqa: E402


# ---------------------------------------------------------------- page

def fmt(v, digits=3):
    return "--" if not isinstance(v, (int, float)) or not math.isfinite(v) else ("%.*g" % (digits, v))


def summary_table(summary):
    methods = method_order(summary.get("methods", {}).keys())
    metrics = [k for k in HEADLINE if any(k in summary["methods"][m] for m in methods)]
    if not methods or not metrics:
        return []
    rows = []
    for m in methods:
        cells = []
        for k in metrics:
            s = summary["methods"][m].get(k)
            if not s:
                cells.append("--")
                continue
            ci = s.get("ci95") or [None, None]
            cells.append("%s (%s) [%s, %s]" % (fmt(s.get("mean")), fmt(s.get("median")), fmt(ci[0]), fmt(ci[1])))
        rows.append([name(m)] + cells + [str(summary.get("failures", {}).get(m, 0))])
    return [("table", ["method"] + metrics + ["failed"], rows),
            ("p", "Cells: mean (median) [95 % bootstrap CI of the mean] over runs; failed runs excluded. Method "
                  "names are winta's own; a published program in parentheses is the one the paper compares with.")]


TITLES = {"heading_error_vs_time": "Heading error over time", "position_error_vs_time": "Position error over time",
          "winta_decisions_timeline": "WinTA-GIL decisions in one run", "trajectory": "Trajectory of one run",
          "winta_decisions_batch": "WinTA-GIL decisions over the batch",
          "paired_verdicts": "Where each WinTA-GIL variant is better, equal or worse"}


def title_of(stem):
    if stem in TITLES:
        return TITLES[stem]
    for prefix, what in (("nees_epochs_", "Per-epoch NEES: "), ("dist_", "Distribution of "),
                         ("paired_heatmap_", "Paired difference per sweep point: "),
                         ("sweep_", "Sweep: "), ("heatmap_", "Sweep heat map: "), ("tornado_sobol_", "Sobol indices: "),
                         ("tornado_", "Sweep tornado: ")):
        if stem.startswith(prefix):
            return what + stem[len(prefix):]
    return stem.replace("_", " ")


def identical_runs(runs, a, b, metric):
    """(k, n): runs where a and b both report the metric, and those where the values are equal."""
    k = n = 0
    for r in runs:
        va, vb = (r.get("methods", {}).get(m, {}) for m in (a, b))
        if va.get("failed", 0) or vb.get("failed", 0):
            continue
        x, y = va.get(metric), vb.get(metric)
        if isinstance(x, (int, float)) and isinstance(y, (int, float)) and math.isfinite(x) and math.isfinite(y):
            n += 1
            k += x == y
    return k, n


def paired_table(summary, runs):
    paired = summary.get("paired", {})
    rows = []
    prefix = "winta_gil_vs_"
    for other in method_order([k[len(prefix):] for k in paired if k.startswith(prefix)]):
        key = prefix + other
        for k in ("heading_rmse_deg", "position_rmse_m", "recovery_heading_rmse_deg"):
            p = paired[key].get(k)
            if not p:
                continue
            n = p.get("n", 0)
            ident = p.get("identical")
            if ident is None and runs:
                ident, n = identical_runs(runs, "winta_gil", other, k)
            same = ident is not None and n and ident == n
            rows.append([name(other), k, str(n), "identical in %s of %s runs" % (ident if ident is not None else "?", n),
                         "--" if same else fmt(p.get("wilcoxon_p")), "--" if same else fmt(p.get("win_rate")),
                         fmt(p.get("median_diff"))])
    if not rows:
        return []
    return [("h2", "WinTA-GIL against each method, paired by run"),
            ("table", ["other", "metric", "runs", "identical runs", "Wilcoxon p", "win rate", "median diff"], rows),
            ("p", "Differences WinTA-GIL - other per run (negative: WinTA-GIL lower). Where the two are identical in "
                  "every run no test is made (--). Win rate: fraction of runs with a strictly lower WinTA-GIL value.")]


class Report:
    """One results directory: its inputs, the figures made so far, their captions and the notes of
    the steps that failed (a broken input drops its part, never the page)."""

    def __init__(self, d, max_series_runs):
        self.dir, self.figdir = d, os.path.join(d, "figures")
        os.makedirs(self.figdir, exist_ok=True)
        self.made, self.notes, self.captions = [], [], {}
        self.summary, self.runs, self.series, self.sweep = None, [], [], None
        self.summary = self.read_json("summary.json")
        self.step("runs.jsonl", lambda: self.runs.extend(load_runs(os.path.join(d, "runs.jsonl"))))
        self.step("series", lambda: self.series.extend(load_series(d, max_series_runs)))
        self.sweep = self.read_json("sweep.json")
        self.nees = self.read_json("nees_epochs.json")
        root = os.path.join(d, "series")
        self.n_saved = sum(os.path.exists(os.path.join(root, r, "truth.tum")) for r in os.listdir(root)) \
            if os.path.isdir(root) else None
        self.n_total = (self.summary or {}).get("runs", {}).get("total") or (len(self.runs) if self.runs else None)
        if not self.series and not self.runs:  # a `winta run` directory: one run, no batch
            one = self.step("run directory", lambda: load_run_dir(d)) or ([], [])
            self.series.extend(one[0])
            self.runs.extend(one[1])
        self.counts = batch_counts(self.runs) if self.runs else {}

    def read_json(self, fn):
        try:
            return load_json(os.path.join(self.dir, fn))
        except Exception as e:  # noqa: BLE001
            self.notes.append("%s unreadable (%s)" % (fn, e))
            return None

    def step(self, label, fn):
        try:
            return fn()
        except Exception as e:  # noqa: BLE001 - one broken input must not stop the page
            warn("%s failed: %s" % (label, e))
            traceback.print_exc(file=sys.stderr)
            self.notes.append("%s: skipped (%s)" % (label, e))
            return None

    def fig(self, label, fn):
        n = len(self.made)
        cap = self.step(label, fn)
        if len(self.made) > n and cap:
            self.captions[self.made[-1]] = cap

    def figures(self):
        series, runs, figdir, made = self.series, self.runs, self.figdir, self.made
        if series:
            self.fig("heading error vs time", lambda: fig_error_vs_time(series, figdir, made, "heading", self.n_total,
                                                                        self.n_saved))
            self.fig("position error vs time", lambda: fig_error_vs_time(series, figdir, made, "position", self.n_total,
                                                                         self.n_saved))
            rep = representative(series, runs)
            if rep is not None:
                self.fig("WinTA-GIL timeline", lambda: fig_timeline(rep, figdir, made, save, chosen=len(series) > 1))
            self.fig("trajectory", lambda: fig_trajectory(series[0], figdir, made))
        if self.counts and len(runs) > 1:
            self.fig("WinTA-GIL counts", lambda: fig_batch_counts(self.counts, figdir, made, save))
        if len(runs) > 1:
            self.step("distributions", lambda: fig_distributions(runs, figdir, made))
        if self.nees:
            for stem, cap in self.step("per-epoch NEES", lambda: fig_nees_epochs(self.nees, figdir, made, save)) or []:
                self.captions[stem] = cap
        if self.sweep:
            self.step("sweep", lambda: fig_sweep(self.sweep, figdir, made))
            for stem, cap in self.step("sweep paired", lambda: sweep_figures(self.sweep, figdir, made, save)) or []:
                self.captions[stem] = cap

    def blocks(self):
        out = [("h1", "winta report: %s" % os.path.basename(os.path.abspath(self.dir)))]
        if self.summary:
            r = self.summary.get("runs", {})
            out.append(("p", "Runs: %s total, %s ok, %s failed." % (r.get("total", "?"), r.get("ok", "?"),
                                                                   r.get("failed", "?"))))
            out += self.step("summary table", lambda: summary_table(self.summary)) or []
            out += self.step("paired table", lambda: paired_table(self.summary, self.runs)) or []
            if self.summary.get("nees_epochs"):
                out += self.step("per-epoch NEES table", lambda: nees_table(self.summary["nees_epochs"])) or []
        elif self.n_total:
            out.append(("p", "%d runs in runs.jsonl (no summary.json)." % len(self.runs)))
        elif self.runs:
            out.append(("p", "One `winta run` (metrics.json, events.jsonl and the trajectories of this directory)."))
        if self.counts:
            header, rows = counts_table(self.counts)
            out += [("h2", "WinTA-GIL decisions per run (mean over runs)"), ("table", header, rows)]
        for stem in self.made:
            out += [("h2", title_of(stem)), ("fig", stem, self.captions.get(stem, ""))]
        if not self.made:
            out.append(("p", "No figures: no series/, runs.jsonl or sweep.json found."))
        if self.notes:
            out += [("h2", "Notes"), ("table", ["note"], [[n] for n in self.notes])]
        return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir")
    ap.add_argument("--max-series-runs", type=int, default=200)
    args = ap.parse_args()
    if not os.path.isdir(args.dir):
        warn("%s is not a directory" % args.dir)
        return 2
    rep = Report(args.dir, args.max_series_runs)
    rep.figures()
    blocks = rep.blocks()
    with open(os.path.join(args.dir, "report.md"), "w") as f:
        f.write(to_markdown(blocks))
    with open(os.path.join(args.dir, "report.html"), "w") as f:
        f.write(to_html(blocks, rep.figdir))
    print("report.py: wrote %s and report.html with %d figures" % (os.path.join(args.dir, "report.md"), len(rep.made)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
