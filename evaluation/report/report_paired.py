"""Paired differences A - B per sweep point: verdicts, heat maps with CI and significance, and a
one-figure summary of where each WinTA-GIL variant is better, equal or worse.

Used by report.py (from sweep.json's per-point "paired" block, the C++ statistics) and by
tools/sensitivity_report.py (from its run-by-run recomputation). A cell is a dict:
  {"mean_diff", "ci": (lo, hi), "p", "n", "identical"}   (identical: runs with A == B exactly)
"""
import math

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import ListedColormap

from report_io import name

VARIANTS = ["winta_gil", "winta_gil_consistent"]
REFERENCES = ["baseline", "gnss_ins"]
VERDICTS = ["better", "equal", "worse", "identical", "n<2"]
VERDICT_COLORS = {"better": "#4daf4a", "equal": "#ffffbf", "worse": "#e41a1c", "identical": "#bdbdbd", "n<2": "#ffffff"}
ALPHA = 0.05


def finite(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def verdict(c):
    """better / worse when the 95 % CI of the mean difference excludes 0 (lower error is better),
    identical when A == B in every run, else equal."""
    n = c.get("n") or 0
    if n and c.get("identical") == n:
        return "identical"
    if n < 2:
        return "n<2"
    lo, hi = c.get("ci", (math.nan, math.nan))
    if finite(hi) and hi < 0:
        return "better"
    if finite(lo) and lo > 0:
        return "worse"
    return "equal"


def significant(c):
    """Marked with *: the CI excludes 0 and the signed-rank test agrees (p < 0.05)."""
    return verdict(c) in ("better", "worse") and finite(c.get("p")) and c["p"] < ALPHA


def from_sweep_json(d):
    """A cell from sweep.json's paired entry (evaluation/sweep.cpp)."""
    ci = d.get("ci95") or [None, None]
    return {"mean_diff": d.get("mean_diff"), "ci": (ci[0] if finite(ci[0]) else math.nan,
                                                    ci[1] if finite(ci[1]) else math.nan),
            "p": d.get("wilcoxon_p"), "n": d.get("n") or 0, "identical": d.get("identical")}


def cell_text(c):
    if verdict(c) == "identical":
        return "identical\n(%d runs)" % c["n"]
    lo, hi = c["ci"]
    return "%+.2g%s\n[%+.2g, %+.2g]\np=%.2g" % (c["mean_diff"], "*" if significant(c) else "", lo, hi,
                                                c["p"] if finite(c.get("p")) else math.nan)


def draw_heatmap(ax, cells, xlabels, ylabels, label, origin="lower"):
    """cells: {(row, col): cell}; colour = mean difference (blue: A better), text = mean [CI], p.
    origin "lower": row 0 at the bottom (a numeric parameter growing upwards), "upper": at the top."""
    z = np.full((len(ylabels), len(xlabels)), np.nan)
    for (i, j), c in cells.items():
        if finite(c.get("mean_diff")):
            z[i, j] = c["mean_diff"]
    m = np.nanmax(np.abs(z)) if np.isfinite(z).any() else 1.0
    m = m if m > 0 else 1.0
    im = ax.imshow(z, origin=origin, aspect="auto", cmap="RdBu_r", vmin=-m, vmax=m)
    for (i, j), c in cells.items():
        if finite(c.get("mean_diff")):
            ax.text(j, i, cell_text(c), ha="center", va="center", fontsize=6.5,
                    color="w" if abs(z[i, j]) > 0.6 * m else "k", fontweight="bold" if significant(c) else "normal")
    ax.set_xticks(range(len(xlabels)), xlabels, fontsize=7)
    ax.set_yticks(range(len(ylabels)), ylabels, fontsize=7)
    plt.colorbar(im, ax=ax, label=label)


def draw_verdicts(ax, cells, xlabels, ylabels, xrotation=0):
    """cells: {(row, col): cell}; colour = verdict, text = mean difference (* significant)."""
    z = np.full((len(ylabels), len(xlabels)), np.nan)
    for (i, j), c in cells.items():
        z[i, j] = VERDICTS.index(verdict(c))
    ax.imshow(z, aspect="auto", cmap=ListedColormap([VERDICT_COLORS[v] for v in VERDICTS]), vmin=-0.5,
              vmax=len(VERDICTS) - 0.5)
    for (i, j), c in cells.items():
        t = "=" if verdict(c) == "identical" else "%+.2g%s" % (c["mean_diff"], "*" if significant(c) else "")
        ax.text(j, i, t, ha="center", va="center", fontsize=6.5)
    ax.set_xticks(range(len(xlabels)), xlabels, fontsize=7, rotation=xrotation, ha="right" if xrotation else "center")
    ax.set_yticks(range(len(ylabels)), ylabels, fontsize=7)
    handles = [plt.Rectangle((0, 0), 1, 1, fc=VERDICT_COLORS[v], ec="k", lw=0.4) for v in VERDICTS[:4]]
    ax.legend(handles, ["better (CI < 0)", "equal (CI contains 0)", "worse (CI > 0)", "identical in every run"],
              fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)


def pair_label(a, b):
    return "%s - %s" % (name(a), name(b))


def counts(cells):
    """{verdict: k} over the cells, for the caption."""
    out = {}
    for c in cells.values():
        v = verdict(c)
        out[v] = out.get(v, 0) + 1
    return out


SWEEP_METRICS = ["heading_rmse_deg", "startup_heading_rmse_deg", "recovery_heading_rmse_deg", "position_rmse_m"]


def value_label(v):
    """A swept value as text: booleans as true/false, numbers %g."""
    if isinstance(v, bool):
        return "true" if v else "false"
    return "%g" % v if isinstance(v, (int, float)) else str(v)


def levels(points, prm):
    """The distinct values of sweep parameter prm over the points, sorted when all are numbers."""
    vals = []
    for p in points:
        v = p["params"].get(prm)
        if v not in vals:
            vals.append(v)
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in vals):
        vals.sort()
    return vals


def sweep_cells(sweep):
    """{(pair, metric): {point index: cell}} of the WinTA-GIL variants' pairs in sweep.json."""
    out = {}
    for p in sweep.get("points", []):
        for key, per in (p.get("paired") or {}).items():
            a, _, b = key.partition("_vs_")
            if a not in VARIANTS or b not in REFERENCES:
                continue
            for k, d in per.items():
                if k in SWEEP_METRICS and finite(d.get("mean_diff")):
                    out.setdefault(((a, b), k), {})[p["index"]] = from_sweep_json(d)
    return out


def _unit(k):
    return "m" if k.endswith("_m") else "deg"


def _heatmap_1d(points, param, pairs, cells, k):
    lv = levels(points, param)
    grid = {}
    for i, pr in enumerate(pairs):
        for idx, c in cells.get((pr, k), {}).items():
            p = next(q for q in points if q["index"] == idx)
            grid[(i, lv.index(p["params"][param]))] = c
    fig, ax = plt.subplots(figsize=(1.3 * len(lv) + 4.5, 0.8 * len(pairs) + 1.8))
    draw_heatmap(ax, grid, [value_label(v) for v in lv], ["A = %s\nB = %s" % (name(a), name(b)) for a, b in pairs],
                 "A - B [%s]" % _unit(k), origin="upper")
    ax.set_xlabel(param)
    return fig


def _heatmap_2d(points, params, pairs, cells, k):
    """One panel per (variant, reference): rows = the second parameter's levels, columns = the first's."""
    pa, pb = params
    la, lb = levels(points, pa), levels(points, pb)
    vs = [a for a in VARIANTS if any(pr[0] == a for pr in pairs)]
    rs = [b for b in REFERENCES if any(pr[1] == b for pr in pairs)]
    fig, axes = plt.subplots(len(vs), len(rs), figsize=(5.6 * len(rs), 0.5 * len(lb) * len(vs) + 2.6 * len(vs)),
                             squeeze=False)
    for (r, a), (c, b) in ((x, y) for x in enumerate(vs) for y in enumerate(rs)):
        ax, grid = axes[r][c], {}
        for idx, cell in cells.get(((a, b), k), {}).items():
            p = next(q for q in points if q["index"] == idx)
            grid[(lb.index(p["params"][pb]), la.index(p["params"][pa]))] = cell
        if not grid:
            ax.set_visible(False)
            continue
        draw_heatmap(ax, grid, [value_label(v) for v in la], [value_label(v) for v in lb], "A - B [%s]" % _unit(k))
        ax.set_xlabel(pa, fontsize=8)
        ax.set_ylabel(pb if c == 0 else "", fontsize=8)
        ax.set_title("A = %s, B = %s" % (name(a), name(b)), fontsize=8)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    return fig


def _verdict_figure(points, params, rows, cells):
    """Every (pair, metric) (rows) x every point (columns), coloured by verdict."""
    labels = [", ".join("%s=%s" % (q.split(".")[-1], value_label(p["params"][q])) for q in params if q in p["params"])
              for p in points]
    grid = {}
    for i, row in enumerate(rows):
        for j, p in enumerate(points):
            if p["index"] in cells[row]:
                grid[(i, j)] = cells[row][p["index"]]
    short = {"heading_rmse_deg": "heading RMSE", "startup_heading_rmse_deg": "startup heading RMSE",
             "recovery_heading_rmse_deg": "recovery heading RMSE", "position_rmse_m": "position RMSE"}
    fig, ax = plt.subplots(figsize=(0.9 * len(points) + 7.5, 0.34 * len(rows) + 2.2))
    draw_verdicts(ax, grid, labels, ["%s: %s vs %s" % (short.get(k, k), name(a), name(b)) for (a, b), k in rows],
                  xrotation=30 if len(points) > 3 else 0)
    n = counts(grid)
    ax.set_title("Where each WinTA-GIL variant is better, equal or worse, per sweep point (%s)" % ", ".join(
        "%s %d" % (v, n[v]) for v in VERDICTS if v in n), fontsize=9)
    return fig


def sweep_figures(sweep, figdir, made, save):
    """Heat maps of the paired differences per metric (1 or 2 swept parameters) and one verdict
    summary; returns [(stem, caption)]."""
    points = [p for p in sweep.get("points", []) if "params" in p]
    params = sweep.get("params", [])
    cells = sweep_cells(sweep)
    if sweep.get("kind") != "grid" or not points or not cells or len(params) > 2:
        return []
    out = []
    n_min = min((c["n"] for per in cells.values() for c in per.values() if c.get("n")), default=0)
    few = 0 < n_min < 10
    pairs = [pr for pr in ((a, b) for a in VARIANTS for b in REFERENCES) if any(pr == c[0] for c in cells)]
    metrics = [k for k in SWEEP_METRICS if any(k == c[1] for c in cells)]
    for k in metrics:
        fig = _heatmap_1d(points, params[0], pairs, cells, k) if len(params) == 1 else \
            _heatmap_2d(points, params, pairs, cells, k)
        fig.suptitle("%s: paired difference A - B per point (blue: A lower), 95 %% CI, Wilcoxon p; "
                     "* and bold: CI excludes 0 and p < 0.05" % k, fontsize=8)
        save(fig, figdir, "paired_heatmap_" + k, made)
        out.append(("paired_heatmap_" + k, "Paired difference of %s, run by run with common random numbers, per "
                    "sweep point: mean [95 %% bootstrap CI], two-sided Wilcoxon signed-rank p (sweep.json).%s" % (
                        k, " With %d runs a point, p cannot go below %.2g: more runs are needed for significance."
                        % (n_min, 2.0 / 2 ** n_min) if few else "")))
    rows = [(pr, k) for k in metrics for pr in pairs if (pr, k) in cells]
    save(_verdict_figure(points, params, rows, cells), figdir, "paired_verdicts", made)
    out.append(("paired_verdicts", "Every variant, reference and metric (rows) at every sweep point (columns): "
                "better / worse when the 95 %% CI of the mean paired difference excludes 0, identical when the two "
                "methods gave the same value in every run; cell text: mean difference, * when also p < 0.05.%s" % (
                    " Caution: with %d runs a point the bootstrap CI of the mean is too narrow; read the colours as "
                    "a smoke test." % n_min if few else "")))
    return out
