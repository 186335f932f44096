#!/usr/bin/python3
"""Report of the sensitivity study (tools/sensitivity.sh): paired differences per sweep point.

Usage: sensitivity_report.py [DIR]   (default results/sensitivity)

DIR/<factor>/ is a `winta sweep` directory (sweep_def.json, sweep.json, points/<k>/runs.jsonl)
plus factor.json from the driver. For every point and every pair (WinTA-GIL variant - reference)
the differences are taken run by run (the runs of a point share their seeds with the runs of
every other point and every method of a run sees the same data), over the runs where both
methods report the metric. Per point: mean difference, 95 % percentile-bootstrap CI of the mean
(B = 2000, as evaluation/statistics.cpp), two-sided Wilcoxon signed-rank p (scipy.stats.wilcoxon
when Debian's python3-scipy is installed, else the normal approximation with tie and continuity
correction of evaluation/wilcoxon.cpp). Verdict: "better" when the CI lies below 0 (lower error),
"worse" when above, else "equal".

Writes DIR/<factor>/sensitivity.{md,json}, DIR/<factor>/paired_<metric>.{png,svg} (1-D factors) or
heat maps (2-D), DIR/sobol/sobol_<metric>.{png,svg}, DIR/summary.{png,svg} and DIR/README.md.
A missing method (e.g. winta_gil_consistent in an older binary) drops its pairs with a note.
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# the paired-difference figures are shared with `winta report` (evaluation/report/report_paired.py)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "evaluation", "report"))
import report_paired  # noqa: E402

try:
    from scipy.stats import wilcoxon as scipy_wilcoxon
except ImportError:  # pragma: no cover - Debian 12 python3-scipy is optional
    scipy_wilcoxon = None

VARIANTS = ["winta_gil", "winta_gil_consistent"]
REFERENCES = ["baseline", "gnss_ins"]
# heading metrics the study is about: whole run, startup span, recovery span(s); the *_acting_*
# spans start evaluation.acting_delay_s (10 s) later, when a WinTA-GIL window can exist at all
METRIC_ORDER = ["heading_rmse_deg", "startup_heading_rmse_deg", "startup_acting_heading_rmse_deg",
                "recovery_heading_rmse_deg", "recovery_acting_heading_rmse_deg",
                "recovery_first_epoch_heading_rmse_deg", "recovery_first_epoch_acting_heading_rmse_deg"]
# the ones drawn per factor, summarised in the one-glance figure and tabulated in README.md
HEADLINE = ["heading_rmse_deg", "startup_acting_heading_rmse_deg", "recovery_heading_rmse_deg",
            "recovery_acting_heading_rmse_deg"]
# convergence: the time after which |heading error| stays below the bound (evaluation/metrics.h);
# NaN = never, so these are tabulated as "converged k/n, median time", never as paired means
CONVERGENCE = [("convergence_time_1_s", "startup 1°"), ("convergence_time_0p5_s", "startup 0.5°"),
               ("convergence_time_s", "startup 0.1°"), ("recovery_convergence_time_1_s", "recovery 1°"),
               ("recovery_convergence_time_0p5_s", "recovery 0.5°"), ("recovery_convergence_time_s", "recovery 0.1°")]
CONVERGENCE_METHODS = ["baseline", "winta_gil", "winta_gil_consistent", "gnss_ins"]
BOOT = 2000
LEVEL = 0.95


def load_runs(path):
    out = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            try:
                r = json.loads(line)
            except ValueError:
                continue  # a truncated tail of an interrupted batch
            # a run whose status is "failed" may still hold the methods that did not fail (their
            # own "failed" flag is 0); value() leaves out only the failed methods
            out.append(r)
    out.sort(key=lambda r: r.get("run", 0))
    return out


def value(run, method, metric):
    m = run.get("methods", {}).get(method)
    if not m or m.get("failed", 0) == 1:
        return None
    v = m.get(metric)
    return float(v) if isinstance(v, (int, float)) and math.isfinite(v) else None


def convergence_cell(runs, method, metric):
    """'median s (k/n)': median time over the k runs that converged, of the n where it applies."""
    n, t = 0, []
    for r in runs:
        m = r.get("methods", {}).get(method)
        if not m or m.get("failed", 0) == 1 or metric not in m:
            continue
        n += 1
        v = m[metric]
        if isinstance(v, (int, float)) and math.isfinite(v):
            t.append(float(v))
    if n == 0:
        return None
    return {"n": n, "k": len(t), "median": float(np.median(t)) if t else math.nan}


def bootstrap_ci(d, seed):
    if len(d) == 0:
        return (math.nan, math.nan)
    if len(d) == 1:
        return (math.nan, math.nan)  # no spread to resample: no verdict from one run
    rng = np.random.default_rng(seed)
    means = rng.choice(d, size=(BOOT, len(d)), replace=True).mean(axis=1)
    tail = 50.0 * (1.0 - LEVEL)
    return tuple(np.percentile(means, [tail, 100.0 - tail]))


def wilcoxon_p(d):
    d = np.asarray([x for x in d if x != 0.0])
    n = len(d)
    if n == 0:
        return 1.0
    if scipy_wilcoxon is not None:
        return float(scipy_wilcoxon(d).pvalue)
    ranks = rank_abs(d)
    w = ranks[d > 0].sum()
    _, counts = np.unique(np.abs(d), return_counts=True)
    var = n * (n + 1) * (2 * n + 1) / 24.0 - (counts ** 3 - counts).sum() / 48.0
    if var <= 0:
        return 1.0
    z = (abs(w - n * (n + 1) / 4.0) - 0.5) / math.sqrt(var)
    return min(1.0, math.erfc(max(z, 0.0) / math.sqrt(2.0)))


def rank_abs(d):
    a = np.abs(d)
    order = np.argsort(a, kind="mergesort")
    ranks = np.empty(len(a))
    i = 0
    while i < len(a):
        j = i
        while j + 1 < len(a) and a[order[j + 1]] == a[order[i]]:
            j += 1
        ranks[order[i:j + 1]] = 0.5 * (i + j) + 1.0
        i = j + 1
    return ranks


def paired(runs, a, b, metric, seed):
    va, vb, d = [], [], []
    for r in runs:
        x, y = value(r, a, metric), value(r, b, metric)
        if x is not None and y is not None:
            va.append(x)
            vb.append(y)
            d.append(x - y)
    if not d:
        return None
    lo, hi = bootstrap_ci(np.asarray(d), seed)
    c = {"n": len(d), "mean_a": float(np.mean(va)), "mean_b": float(np.mean(vb)), "mean_diff": float(np.mean(d)),
         "median_diff": float(np.median(d)),
         "ci": (float(lo), float(hi)), "p": wilcoxon_p(d), "identical": sum(1 for x in d if x == 0.0)}
    # verdict from the CI ("identical" when A == B in every run); significant (marked in the
    # figures): the CI excludes 0 and the signed-rank test agrees
    c["verdict"] = report_paired.verdict(c)
    c["significant"] = report_paired.significant(c)
    return c


label = report_paired.value_label


def fmt(x, digits=3):
    return "--" if x is None or not isinstance(x, (int, float)) or not math.isfinite(x) else "%.*g" % (digits, x)


def save(fig, stem):
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(stem + "." + ext, dpi=120)
    plt.close(fig)


class Factor:
    def __init__(self, d):
        self.dir = d
        self.name = os.path.basename(d.rstrip("/"))
        self.defn = json.load(open(os.path.join(d, "sweep_def.json")))
        self.sweep = json.load(open(os.path.join(d, "sweep.json")))
        fj = os.path.join(d, "factor.json")
        self.meta = json.load(open(fj)) if os.path.exists(fj) else {}
        self.params = self.sweep.get("params", [])
        self.kind = self.sweep.get("kind", "grid")
        self.points = []
        for p in self.sweep.get("points", []):
            runs = load_runs(os.path.join(d, "points", str(p["index"]), "runs.jsonl"))
            self.points.append({"index": p["index"], "params": p["params"], "runs": runs})
        # common random numbers: every point must hold the same (run, seed) pairs
        seeds = [sorted((r.get("run"), r.get("seed")) for r in p["runs"]) for p in self.points]
        self.crn = all(s == seeds[0] for s in seeds) if seeds else True
        methods = {m for p in self.points for r in p["runs"] for m in r.get("methods", {})}
        self.methods = methods
        self.pairs = [(a, b) for a in VARIANTS for b in REFERENCES if a in methods and b in methods]
        self.missing = [m for m in VARIANTS + REFERENCES if m not in methods]
        found = {k for p in self.points for r in p["runs"] for mm in r.get("methods", {}).values() for k in mm}
        extra = sorted(k for k in found if k.endswith("heading_rmse_deg") and k not in METRIC_ORDER and
                       (k.startswith("startup_") or k.startswith("recovery_")) and not k[len("recovery_"):][:1].isdigit())
        self.metrics = [m for m in METRIC_ORDER if m in found] + extra
        self.results = {}  # (point index, a, b, metric) -> paired()
        for p in self.points:
            for a, b in self.pairs:
                for k in self.metrics:
                    seed = hash_seed(self.name, p["index"], a, b, k)
                    self.results[(p["index"], a, b, k)] = paired(p["runs"], a, b, k, seed)

    def levels(self, prm):
        return report_paired.levels(self.points, prm)

    def point_label(self, p):
        return ", ".join("%s=%s" % (short(k), label(p["params"][k])) for k in self.params if k in p["params"])

    def conditions(self):
        scen = self.meta.get("scenario_file") or self.defn.get("scenario")
        cmd = self.meta.get("command", [])
        sets = [cmd[i + 1] for i in range(len(cmd) - 1) if cmd[i] == "--set"]
        seeds = self.defn.get("master_seed")
        runs = self.defn.get("runs")
        return scen, runs, seeds, sets


def hash_seed(*parts):
    h = 1469598103934665603
    for ch in "|".join(str(p) for p in parts):
        h = ((h ^ ord(ch)) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


def short(key):
    return key.split(".")[-1]


def factor_markdown(f):
    scen, runs, seed, sets = f.conditions()
    out = ["# Sensitivity: %s" % f.name, ""]
    if f.meta.get("title"):
        out += [f.meta["title"], ""]
    out += ["Conditions: scenario `%s`, %s runs per point, master seed %s (run i has seed derive_run_seed(%s, i) "
            "at every point)%s." % (scen, runs, seed, seed, (", with " + ", ".join("`%s`" % s for s in sets)) if sets else ""),
            ""]
    out += ["Common random numbers: %s." % ("the same run seeds at every point" if f.crn else
                                               "NOT the same run seeds at every point (an interrupted point?)"), ""]
    if f.sweep.get("replaced_draws"):
        out += ["The sweep value replaces the monte_carlo.vary draw of: %s (the other draws are unchanged)." %
                ", ".join("`%s`" % k for k in f.sweep["replaced_draws"]), ""]
    if f.missing:
        out += ["Not in these runs: %s (their pairs are left out)." % ", ".join(f.missing), ""]
    out += ["Paired difference = A - B per run (negative: A has the lower error); 95 % bootstrap CI of the mean "
            "difference; Wilcoxon signed-rank p; verdict from the CI.", ""]
    if f.kind == "sampled":
        # a sampled design's content is its indices; its points' paired tables (128+ rows per
        # metric and pair) are in sweep.md / sweep.json
        return "\n".join(out + sobol_markdown(f)) + "\n"
    for k in f.metrics:
        out += ["## %s" % k, "", "| point | A - B | n | mean A | mean B | mean diff | 95 % CI | Wilcoxon p | verdict |",
                "|---|---|---|---|---|---|---|---|---|"]
        for p in f.points:
            for a, b in f.pairs:
                r = f.results.get((p["index"], a, b, k))
                if not r:
                    continue
                out.append("| %s | %s - %s | %d | %s | %s | %s | [%s, %s] | %s | %s |" % (
                    f.point_label(p), a, b, r["n"], fmt(r["mean_a"]), fmt(r["mean_b"]), fmt(r["mean_diff"]),
                    fmt(r["ci"][0]), fmt(r["ci"][1]), fmt(r["p"], 2), r["verdict"]))
        out.append("")
    out += convergence_markdown(f)
    out += decisions_markdown(f)
    if f.kind == "sampled":
        out += sobol_markdown(f)
    return "\n".join(out) + "\n"


def convergence_markdown(f):
    """Per point and method: median convergence time over the runs that converged (k of n)."""
    keys = [(k, t) for k, t in CONVERGENCE if any(k in m for p in f.points for r in p["runs"]
                                                 for m in r.get("methods", {}).values())]
    methods = [m for m in CONVERGENCE_METHODS if m in f.methods]
    if not keys or not methods:
        return []
    out = ["## Heading convergence: median time [s] over the runs that converged (converged / runs)", "",
           "Startup: from motion onset until the first outage begins; recovery: from the first FIX back until the "
           "next outage or the end, the slowest recovery of a run. A run that never stays below the bound counts "
           "in the runs, not in the median.", "",
           "| point | method | " + " | ".join(t for _, t in keys) + " |", "|---|---|" + "---|" * len(keys)]
    for p in f.points:
        for m in methods:
            cells = []
            for k, _ in keys:
                c = convergence_cell(p["runs"], m, k)
                cells.append("--" if not c else "%s (%d/%d)" % (fmt(c["median"]), c["k"], c["n"]))
            out.append("| %s | %s | %s |" % (f.point_label(p), m, " | ".join(cells)))
    return out + [""]


def decisions_markdown(f):
    """Mean per run of the WinTA-GIL decision counters (winta_* numbers in runs.jsonl), if any."""
    keys = sorted({k for p in f.points for r in p["runs"] for m in VARIANTS
                   for k, v in r.get("methods", {}).get(m, {}).items()
                   if k.startswith("winta_") and isinstance(v, (int, float)) and not isinstance(v, bool)})
    if not keys:
        return []
    out = ["## WinTA-GIL decisions (mean per run)", "", "| point | method | " + " | ".join(keys) + " |",
           "|---|---|" + "---|" * len(keys)]
    for p in f.points:
        for m in VARIANTS:
            if m not in f.methods:
                continue
            cells = []
            for k in keys:
                v = [value(r, m, k) for r in p["runs"]]
                v = [x for x in v if x is not None]
                cells.append(fmt(float(np.mean(v))) if v else "--")
            out.append("| %s | %s | %s |" % (f.point_label(p), m, " | ".join(cells)))
    return out + [""]


def sobol_markdown(f, blocks=("sobol_paired", "sobol")):
    out = []
    titles = {"sobol_paired": "paired difference", "sobol": "metric mean"}
    for block, title in ((b, titles[b]) for b in blocks):
        for k, per in sorted((f.sweep.get(block) or {}).items()):
            if k not in f.metrics:
                continue
            for who in sorted(per):
                if block == "sobol" and who not in VARIANTS + REFERENCES:
                    continue
                if block == "sobol_paired" and not any(who == "%s_vs_%s" % ab for ab in f.pairs):
                    continue
                out += ["## Sobol indices of %s (%s: %s)" % (k, title, who), "",
                        "| factor | S1 | S1 95 % CI | ST | ST 95 % CI |", "|---|---|---|---|---|"]
                for prm, s in per[who].items():
                    out.append("| %s | %s | [%s, %s] | %s | [%s, %s] |" % (
                        prm, fmt(s.get("S1")), fmt((s.get("S1_ci") or [None, None])[0]),
                        fmt((s.get("S1_ci") or [None, None])[1]), fmt(s.get("ST")),
                        fmt((s.get("ST_ci") or [None, None])[0]), fmt((s.get("ST_ci") or [None, None])[1])))
                out.append("")
    return out


def factor_json(f):
    """The numbers of sensitivity.md, for scripts (results/README conclusions, tests)."""
    scen, runs, seed, sets = f.conditions()
    rows = []
    for p in (f.points if f.kind == "grid" else []):
        for a, b in f.pairs:
            for k in f.metrics:
                r = f.results.get((p["index"], a, b, k))
                if r:
                    rows.append(dict(r, point=p["index"], params=p["params"], a=a, b=b, metric=k, ci=list(r["ci"])))
    return {"factor": f.name, "scenario": scen, "runs": runs, "master_seed": seed, "sets": sets,
            "common_random_numbers": f.crn, "missing_methods": f.missing, "rows": rows}


def fig_1d(f, k):
    """Mean paired difference per level with its 95 % CI: against the Baseline (top, symmetric-log
    axis so that 0.001 deg and 10 deg differences are both readable) and against gnss_ins (bottom)."""
    prm = f.params[0]
    lv = f.levels(prm)
    panels = [[ab for ab in f.pairs if ab[1] == ref] for ref in REFERENCES]
    panels = [pp for pp in panels if pp]
    if not panels:
        return
    fig, axes = plt.subplots(len(panels), 1, figsize=(7, 2.9 * len(panels) + 0.6), sharex=True, squeeze=False)
    for ax, pairs in zip(axes[:, 0], panels):
        width = 0.5 / max(1, len(pairs))
        for j, (a, b) in enumerate(pairs):
            xs, ys, lo, hi, sig = [], [], [], [], []
            for p in f.points:
                r = f.results.get((p["index"], a, b, k))
                if not r:
                    continue
                xs.append(lv.index(p["params"][prm]) + (j - (len(pairs) - 1) / 2.0) * width)
                ys.append(r["mean_diff"])
                # no CI from a single run: no error bar
                lo.append(r["mean_diff"] - r["ci"][0] if math.isfinite(r["ci"][0]) else 0.0)
                hi.append(r["ci"][1] - r["mean_diff"] if math.isfinite(r["ci"][1]) else 0.0)
                sig.append(r["significant"])
            if not xs:
                continue
            eb = ax.errorbar(xs, ys, yerr=[lo, hi], fmt="-o", capsize=3, label=report_paired.pair_label(a, b),
                             mfc="none")
            color = eb[0].get_color()
            ax.plot([x for x, s_ in zip(xs, sig) if s_], [y for y, s_ in zip(ys, sig) if s_], "o", color=color)
        ax.axhline(0.0, color="k", lw=0.8)
        if pairs[0][1] == "baseline":
            ax.set_yscale("symlog", linthresh=0.01, linscale=0.5)
        ax.set_ylabel("A - B [deg]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[-1, 0].set_xticks(range(len(lv)), [label(v) for v in lv])
    axes[-1, 0].set_xlabel(prm)
    axes[0, 0].set_title("%s, %s: mean paired difference A - B, 95 %% CI\n(negative: A better; filled: CI excludes 0 "
                         "and Wilcoxon p < 0.05; top axis linear within +-0.01 deg)" % (f.name, k), fontsize=8)
    save(fig, os.path.join(f.dir, "paired_" + k))


def fig_2d(f, k):
    pa, pb = f.params[0], f.params[1]
    la, lb = f.levels(pa), f.levels(pb)
    for a, b in f.pairs:
        cells = {}
        for p in f.points:
            r = f.results.get((p["index"], a, b, k))
            if r:
                cells[(lb.index(p["params"][pb]), la.index(p["params"][pa]))] = r
        if not cells:
            continue
        fig, ax = plt.subplots(figsize=(6.5, 5))
        report_paired.draw_heatmap(ax, cells, [label(v) for v in la], [label(v) for v in lb],
                                   "mean paired difference [deg]")
        ax.set_xlabel(pa)
        ax.set_ylabel(pb)
        ax.set_title("%s, %s\n(mean [95 %% CI], p; *: CI excludes 0 and Wilcoxon p < 0.05; blue: A better)" %
                     (report_paired.pair_label(a, b), k), fontsize=8)
        save(fig, os.path.join(f.dir, "heatmap_%s_%s_vs_%s" % (k, a, b)))


def fig_sobol(f, k):
    per = (f.sweep.get("sobol_paired") or {}).get(k) or {}
    keys = [w for w in ("%s_vs_%s" % ab for ab in sorted(f.pairs, key=lambda ab: REFERENCES.index(ab[1])))
            if w in per]
    if not keys:
        return
    fig, axes = plt.subplots(1, len(keys), figsize=(4.5 * len(keys), 0.45 * len(f.params) + 2), squeeze=False)
    for ax, who in zip(axes[0], keys):
        idx = per[who]
        names = list(idx)
        y = np.arange(len(names))
        for off, key, lab in ((0.2, "ST", "total $S_T$"), (-0.2, "S1", "first-order $S_1$")):
            v = np.array([idx[n].get(key) if idx[n].get(key) is not None else np.nan for n in names], dtype=float)
            ci = np.array([idx[n].get(key + "_ci") or [np.nan, np.nan] for n in names], dtype=float)
            err = np.nan_to_num(np.vstack([v - ci[:, 0], ci[:, 1] - v]).clip(min=0))
            ax.barh(y + off, np.nan_to_num(v), height=0.4, xerr=err, label=lab)
            # indices are shares of the variance: the axis stops at 1.2 and an estimate or CI beyond
            # it (a heavy-tailed output at small N) is written out instead of stretching the axis
            for yy, vv, hi in zip(y + off, v, ci[:, 1]):
                if (math.isfinite(vv) and vv > 1.2) or (math.isfinite(hi) and hi > 1.2):
                    ax.text(1.18, yy, "%.2g (CI to %.2g) >" % (vv, hi), ha="right", va="center", fontsize=6.5,
                            bbox=dict(fc="white", ec="none", alpha=0.85, pad=0.5))
        ax.set_xlim(-0.05, 1.2)
        ax.set_yticks(y, [short(n) for n in names])
        ax.set_title(who, fontsize=8)
        ax.grid(alpha=0.3, axis="x")
        ax.legend(fontsize=7)
    fig.suptitle("Sobol indices of the paired difference of %s (95 %% bootstrap CI)" % k, fontsize=9)
    save(fig, os.path.join(f.dir, "sobol_" + k))


# one-glance figure: verdict (CI of the mean paired difference) and size of the difference
MAGNITUDES = [(0.01, "< 0.01 deg"), (0.1, "0.01-0.1 deg"), (math.inf, ">= 0.1 deg")]
SUMMARY_COLORS = {"better": ["#c7e9c0", "#74c476", "#238b45"], "worse": ["#fcbba1", "#fb6a4a", "#cb181d"]}


def summary_color(c):
    v = report_paired.verdict(c)
    if v not in SUMMARY_COLORS:
        return {"identical": "#bdbdbd", "equal": "#ffffff"}.get(v, "#ffffff")
    size = abs(c["mean_diff"])
    return SUMMARY_COLORS[v][next(i for i, (lim, _) in enumerate(MAGNITUDES) if size < lim)]


def fig_summary(factors, out_dir):
    """Rows: every level of every grid factor; columns: variant x metric vs Baseline; colour: better /
    equal / worse (95 % CI of the mean paired difference) and how much (three classes); text: the
    mean difference and its share of the Baseline's mean."""
    cols = [(a, k) for k in HEADLINE for a in VARIANTS]
    cols = [c for c in cols if any((c[0], "baseline") in f.pairs and c[1] in f.metrics for f in factors)]
    rows = [(f, p) for f in factors if f.kind == "grid" for p in f.points]
    if not rows or not cols:
        return False
    fig, ax = plt.subplots(figsize=(1.25 * len(cols) + 4.5, 0.26 * len(rows) + 2.2))
    counts = {}
    for i, (f, p) in enumerate(rows):
        for j, (a, k) in enumerate(cols):
            r = f.results.get((p["index"], a, "baseline", k))
            if not r:
                continue
            v = report_paired.verdict(r)
            counts[v] = counts.get(v, 0) + 1
            ax.add_patch(plt.Rectangle((j - 0.5, i - 0.5), 1, 1, fc=summary_color(r), ec="#999999", lw=0.3))
            if v == "identical":
                t = "="
            else:
                rel = " %+.0f%%" % (100.0 * r["mean_diff"] / r["mean_b"]) if r["mean_b"] else ""
                t = "%+.2g%s%s" % (r["mean_diff"], "*" if r["significant"] else "", rel)
            ax.text(j, i, t, ha="center", va="center", fontsize=5.5)
    ax.set_xlim(-0.5, len(cols) - 0.5)
    ax.set_ylim(len(rows) - 0.5, -0.5)
    ax.set_xticks(range(len(cols)), ["%s\n%s" % (report_paired.name(a), k.replace("_heading_rmse_deg", "").replace(
        "heading_rmse_deg", "whole run")) for a, k in cols], fontsize=6.5)
    ax.set_yticks(range(len(rows)), ["%s: %s" % (f.name, f.point_label(p)) for f, p in rows], fontsize=6.5)
    # a line between factors
    for i in range(1, len(rows)):
        if rows[i][0] is not rows[i - 1][0]:
            ax.axhline(i - 0.5, color="k", lw=0.8)
    handles, names = [], []
    for v in ("better", "worse"):
        for i, (_, lab) in enumerate(MAGNITUDES):
            handles.append(plt.Rectangle((0, 0), 1, 1, fc=SUMMARY_COLORS[v][i], ec="k", lw=0.4))
            names.append("%s, |mean| %s" % (v, lab))
    handles += [plt.Rectangle((0, 0), 1, 1, fc=c, ec="k", lw=0.4) for c in ("#ffffff", "#bdbdbd")]
    names += ["equal (CI contains 0)", "identical in every run"]
    ax.legend(handles, names, fontsize=6.5, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    ax.set_title("Heading RMSE, WinTA-GIL variant - Baseline [deg], paired per run: mean, * CI excludes 0 and "
                 "Wilcoxon p < 0.05, share of the Baseline's mean\n(%s cells: %s)" % (
                     sum(counts.values()), ", ".join("%s %d" % (v, counts[v]) for v in report_paired.VERDICTS
                                                     if v in counts)), fontsize=7.5)
    save(fig, os.path.join(out_dir, "summary"))
    return True


README_METRICS = ["startup_acting_heading_rmse_deg", "recovery_heading_rmse_deg", "recovery_acting_heading_rmse_deg"]


def diff_cell(r):
    """mean [95 % CI] (share of B's mean; median) p verdict"""
    if not r:
        return "--"
    rel = "%+.0f %%" % (100.0 * r["mean_diff"] / r["mean_b"]) if r["mean_b"] else "--"
    return "%s [%s, %s] (%s; med %s) p=%s %s" % (fmt(r["mean_diff"]), fmt(r["ci"][0]), fmt(r["ci"][1]), rel,
                                                fmt(r["median_diff"], 2), fmt(r["p"], 2), r["verdict"])


def factor_readme_table(f):
    """Per point and headline metric: the Baseline's mean, both variants' paired differences to it
    (paper mode and consistent side by side), gnss_ins's mean, runs; then the figures."""
    scen, runs, seed, _ = f.conditions()
    metrics = [k for k in README_METRICS if k in f.metrics]
    if not metrics:
        return []
    walls = f.meta.get("point_wall_s") or []
    lines = ["## %s (%s, %s runs per point, seed %s)" % (f.name, scen, runs, seed), ""]
    if f.meta.get("title"):
        lines += [f.meta["title"] + ".", ""]
    lines += ["| point | metric [deg] | baseline | winta_gil - baseline | winta_gil_consistent - baseline | gnss_ins | n |"
              " wall [s] |", "|---|---|---|---|---|---|---|---|"]
    for p in f.points:
        wall = walls[p["index"]] if p["index"] < len(walls) and walls[p["index"]] is not None else None
        for j, k in enumerate(metrics):
            a = f.results.get((p["index"], "winta_gil", "baseline", k))
            c = f.results.get((p["index"], "winta_gil_consistent", "baseline", k))
            g = f.results.get((p["index"], "winta_gil", "gnss_ins", k))
            lines.append("| %s | %s | %s | %s | %s | %s | %s | %s |" % (
                f.point_label(p) if j == 0 else "", k.replace("_heading_rmse_deg", ""),
                fmt(a["mean_b"]) if a else "--", diff_cell(a), diff_cell(c), fmt(g["mean_b"]) if g else "--",
                a["n"] if a else "--", ("%.0f" % wall) if (j == 0 and wall is not None) else ""))
    lines += ["", "Columns: the mean over the runs (baseline, gnss_ins) and the mean paired difference [95 %% CI] "
              "(as a share of the Baseline's mean; the median paired difference) with Wilcoxon p; all metrics, the gnss_ins pairs, convergence and the WinTA-GIL decisions: "
              "[%s/sensitivity.md](%s/sensitivity.md)." % (f.name, f.name), ""]
    for k in ("recovery_acting_heading_rmse_deg", "recovery_heading_rmse_deg"):
        if len(f.params) == 1 and os.path.exists(os.path.join(f.dir, "paired_%s.png" % k)):
            lines += ["![%s](%s/paired_%s.png)" % (f.name, f.name, k), ""]
            break
        if len(f.params) == 2 and os.path.exists(os.path.join(f.dir, "heatmap_%s_winta_gil_vs_baseline.png" % k)):
            for a in VARIANTS:
                if os.path.exists(os.path.join(f.dir, "heatmap_%s_%s_vs_baseline.png" % (k, a))):
                    lines += ["![%s %s](%s/heatmap_%s_%s_vs_baseline.png)" % (f.name, a, f.name, k, a), ""]
            break
    return lines


def readme(factors, out_dir, summary_made):
    lines = ["# Sensitivity study (issue 15)", "",
             "Generated by `tools/sensitivity_report.py` from the sweeps of `tools/sensitivity.sh`; do not edit by hand.",
             "Regenerate: `RUNS=<n> tools/sensitivity.sh` (every factor, then this report).", "",
             "Every point of a factor is a Monte-Carlo batch with common random numbers: run i has the same seed at "
             "every point, so the differences are paired run by run (A - B, negative = A has the lower heading "
             "error). Cells: mean difference [95 % bootstrap CI], Wilcoxon signed-rank p; better / worse when the "
             "CI excludes 0.", "",
             "Windows (evaluation/README.md): `startup` = the first 20 s after motion onset; `startup_acting` = "
             "the 20 s from onset + 10 s (`evaluation.acting_delay_s`: N / rate of N = 10 at 1 Hz; a startup "
             "window may hold standstill epochs, so WinTA-GIL can inject earlier, see the decisions), cut at the "
             "outage; `recovery` = the 30 s from the first FIX back; `recovery_acting` = the "
             "30 s from the first FIX back + 10 s; `recovery_first_epoch*` = the same from the first epoch of any "
             "status back.", ""]
    walls = [f.meta.get("wall_s") for f in factors if isinstance(f.meta.get("wall_s"), int)]
    if walls:
        threads = sorted({f.meta.get("threads") for f in factors if f.meta.get("threads")})
        lines += ["Wall time of the sweeps: %.1f min (%s thread(s); per factor in the table)." %
                  (sum(walls) / 60.0, "/".join(str(t) for t in threads) or "?"), ""]
    if summary_made:
        lines += ["![summary](summary.png)", ""]
    lines += ["| factor | levels | scenario | runs per point | master seed | fixed settings | wall [s] |",
              "|---|---|---|---|---|---|---|"]
    for f in factors:
        scen, runs, seed, sets = f.conditions()
        lv = "; ".join("%s: %s" % (short(p), ", ".join(label(v) for v in f.levels(p))) for p in f.params) \
            if f.kind == "grid" else "%d sampled points" % len(f.points)
        lines.append("| [%s](%s/sensitivity.md) | %s | `%s` | %s | %s | %s | %s |" % (
            f.name, f.name, lv, scen, runs, seed, ", ".join("`%s`" % s for s in sets) or "--",
            f.meta.get("wall_s", "--")))
    lines.append("")
    for f in factors:
        if f.kind != "grid":
            continue
        lines += factor_readme_table(f)
    for f in factors:
        if f.kind != "sampled":
            continue
        scen, runs, seed, sets = f.conditions()
        lines += ["## %s: global variance-based analysis (%s, %d points x %s runs, seed %s)" % (
            f.name, scen, len(f.points), runs, seed), "",
            "Saltelli design on a Sobol sequence (N = %s base rows, N (d + 2) points); output of a point: the mean "
            "paired difference over its runs; S1 / ST: Saltelli 2010 / Jansen estimators, 95 %% bootstrap CIs "
            "over the base rows (evaluation/sobol_indices.cpp). Ranges: %s." % (
                f.sweep.get("n_base", len(f.points) // (len(f.params) + 2)),
                ", ".join("`%s`" % a for a in f.defn.get("params", []))), ""]
        lines += sobol_markdown(f, blocks=("sobol_paired",))
        for k in f.metrics:
            if os.path.exists(os.path.join(f.dir, "sobol_%s.png" % k)):
                lines += ["![sobol %s](%s/sobol_%s.png)" % (k, f.name, k), ""]
    few = sorted({f.defn.get("runs") for f in factors if (f.defn.get("runs") or 0) < 10})
    if few:
        lines += ["Caution: factors with %s runs per point: a bootstrap CI of so few paired differences is far too "
                  "narrow and the signed-rank p cannot go below 2 / 2^n; read those rows as a smoke test." %
                  " / ".join(str(r) for r in few), ""]
    missing = sorted({m for f in factors for m in f.missing})
    if missing:
        lines += ["Methods not present in some factors' runs: %s." % ", ".join(missing), ""]
    lines += ["Wilcoxon p: %s." % ("scipy.stats.wilcoxon" if scipy_wilcoxon else
                                  "normal approximation with tie and continuity correction"), ""]
    open(os.path.join(out_dir, "README.md"), "w").write("\n".join(lines))


def main():
    out_dir = sys.argv[1] if len(sys.argv) > 1 else "results/sensitivity"
    factors = []
    for name in sorted(os.listdir(out_dir)) if os.path.isdir(out_dir) else []:
        d = os.path.join(out_dir, name)
        if os.path.exists(os.path.join(d, "sweep.json")) and os.path.exists(os.path.join(d, "sweep_def.json")):
            try:
                factors.append(Factor(d))
            except (OSError, ValueError, KeyError) as e:
                print("sensitivity_report: skipping %s (%s)" % (d, e), file=sys.stderr)
    if not factors:
        print("sensitivity_report: no sweep directories in %s" % out_dir, file=sys.stderr)
        return 2
    for f in factors:
        if not f.crn:
            print("sensitivity_report: %s: the points do not share their run seeds" % f.name, file=sys.stderr)
        open(os.path.join(f.dir, "sensitivity.md"), "w").write(factor_markdown(f))
        json.dump(factor_json(f), open(os.path.join(f.dir, "sensitivity.json"), "w"), indent=1)
        for k in [m for m in f.metrics if m in HEADLINE]:
            if f.kind == "sampled":
                fig_sobol(f, k)
            elif len(f.params) == 1:
                fig_1d(f, k)
            elif len(f.params) == 2:
                fig_2d(f, k)
        if f.missing:
            print("sensitivity_report: %s: no %s in the runs" % (f.name, ", ".join(f.missing)), file=sys.stderr)
    made = fig_summary(factors, out_dir)
    readme(factors, out_dir, made)
    print("sensitivity_report: %d factors -> %s/README.md" % (len(factors), out_dir))
    return 0


if __name__ == "__main__":
    sys.exit(main())
