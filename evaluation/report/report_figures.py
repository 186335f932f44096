"""Figures of report.py (matplotlib, Agg backend set by report.py before import)."""
import json
import math
import os
import warnings

import matplotlib.pyplot as plt
import numpy as np

from report_io import HEADLINE, STATUS_COLORS, color, is_ablation, method_order, name

# ---------------------------------------------------------------- figures

def save(fig, figdir, stem, made):
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(figdir, stem + "." + ext), dpi=130, bbox_inches="tight")
    plt.close(fig)
    made.append(stem)


def shade_outages(ax, outages, onset):
    for a, b in outages:
        ax.axvspan(a - onset, (b if math.isfinite(b) else ax.get_xlim()[1] + onset) - onset, color="0.85",
                   zorder=0, lw=0)


def outage_rug(ax, series, t_hi):
    """One row per run with series: its GNSS outage windows as bars (outages differ between runs)."""
    for i, s in enumerate(series):
        for a, b in s.outages:
            b = b if math.isfinite(b) else t_hi + s.onset
            ax.broken_barh([(a - s.onset, b - a)], (i + 0.1, 0.8), color="0.45", lw=0)
    ax.set_ylim(0, max(1, len(series)))
    ax.set_yticks([])
    ax.set_ylabel("outages\n(%d runs)" % len(series), fontsize=7, rotation=0, ha="right", va="center")
    ax.grid(alpha=0.3, axis="x")


def error_curves(series, m, kind, grid):
    curves = []
    for s in series:
        if m not in s.methods:
            continue
        t, e = s.heading_error_deg(m) if kind == "heading" else s.position_error_m(m)
        if len(t) < 2:
            continue
        curves.append(np.abs(np.interp(grid, t, e, left=np.nan, right=np.nan)))
    return np.array(curves)


def band(c):
    with warnings.catch_warnings():  # all-NaN columns where no run covers the time
        warnings.simplefilter("ignore")
        return np.nanmedian(c, axis=0), np.nanpercentile(c, 5, axis=0), np.nanpercentile(c, 95, axis=0)


def series_caption(n_series, n_total, n_saved=None):
    """How many runs the time-series figures show, and how to get all of them."""
    if not n_total:
        return ""
    n_saved = n_series if n_saved is None else n_saved
    text = ""
    if n_saved > n_series:
        text = "%d of the %d saved series are plotted (winta report --max-series-runs %d plots all). " % (
            n_series, n_saved, n_saved)
    if n_total > n_saved:
        return text + ("%d of the batch's %d runs have saved time series (the first monte_carlo.series_runs runs); "
                       "rerun with --set monte_carlo.series_runs=%d to save and plot all of them." % (
                           n_saved, n_total, n_total))
    return text + "All %d runs of the batch have saved time series." % n_total


def fig_error_vs_time(series, figdir, made, kind, n_total=None, n_saved=None):
    """Top: the median |error| of every method on a log axis (ablations thin and dashed), with the
    outage windows of every plotted run as a rug below it. Bottom: one small panel per main
    method with its 5-95 % band over the runs (the other medians in grey), so that no two bands
    overlap. Returns the caption."""
    methods = method_order({m for s in series for m in s.methods if kind == "position" or m not in s.position_only})
    if not methods:
        return None
    t_lo = min(s.truth[0, 0] - s.onset for s in series)
    t_hi = max(s.truth[-1, 0] - s.onset for s in series)
    grid = np.linspace(t_lo, t_hi, 1000)
    stats = {}
    for m in methods:
        c = error_curves(series, m, kind, grid)
        if len(c):
            stats[m] = band(c) + (len(c),)
    if not stats:
        return None
    main = [m for m in stats if not is_ablation(m)]
    multi = len(series) > 1 and len(main) > 0
    ncol = max(1, min(len(main), 3)) if multi else 1
    nrow = (len(main) + ncol - 1) // ncol if multi else 0
    fig = plt.figure(figsize=(10, 6.0 + 2.2 * nrow))
    outer = fig.add_gridspec(2 if nrow else 1, 1, height_ratios=[5.5, 2.2 * nrow] if nrow else [1], hspace=0.22)
    top = outer[0].subgridspec(2, 1, height_ratios=[4, 1 if len(series) < 20 else 1.5], hspace=0.06)
    ax = fig.add_subplot(top[0])
    rug = fig.add_subplot(top[1], sharex=ax)
    panels = outer[1].subgridspec(nrow, ncol, hspace=0.45, wspace=0.08) if nrow else None
    pos = np.concatenate([v[0][np.isfinite(v[0]) & (v[0] > 0)] for v in stats.values()])
    y_lo = max(np.percentile(pos, 1) / 3.0, 1e-4) if len(pos) else 1e-3
    for m, (med, lo, hi, n) in stats.items():
        secondary = is_ablation(m)
        ax.plot(grid, med, color=color(m), lw=0.9 if secondary else 1.7, ls="--" if secondary else "-",
                alpha=0.85 if secondary else 1.0, zorder=2 if secondary else 3, label=name(m))
    ax.set_yscale("log")
    ax.set_ylim(bottom=y_lo)
    ax.grid(alpha=0.3)
    unit = "deg" if kind == "heading" else "m"
    what = "|heading error|" if kind == "heading" else "3-D position error"
    ax.set_ylabel("%s [%s]" % (what, unit))
    ax.legend(fontsize=7, ncol=3, loc="lower center", bbox_to_anchor=(0.5, 1.01), frameon=False)
    plt.setp(ax.get_xticklabels(), visible=False)
    runs_txt = "%d runs" % len(series) if len(series) > 1 else "run %s" % os.path.basename(series[0].dir)
    over = "median over %s" % runs_txt if len(series) > 1 else runs_txt
    fig.suptitle("%s, %s (log axis; ablations dashed)" % (what, over), fontsize=10, y=0.995)
    outage_rug(rug, series, t_hi)
    rug.set_xlabel("time since motion onset [s]")
    for k, m in enumerate(main if multi else []):
        sub = fig.add_subplot(panels[k // ncol, k % ncol], sharex=ax, sharey=ax)
        med, lo, hi, n = stats[m]
        for o in main:
            if o != m:
                sub.plot(grid, stats[o][0], color="0.75", lw=0.7, zorder=1)
        sub.fill_between(grid, np.maximum(lo, y_lo), hi, color=color(m), alpha=0.25, lw=0, zorder=2)
        sub.plot(grid, med, color=color(m), lw=1.4, zorder=3)
        sub.set_title("%s (%d runs)" % (name(m), n), fontsize=8, color=color(m))
        sub.grid(alpha=0.3)
        sub.tick_params(labelsize=7)
        if k % ncol:
            plt.setp(sub.get_yticklabels(), visible=False)
    save(fig, figdir, kind + "_error_vs_time", made)
    bands = (" Small panels: each main method's median and 5-95 % band over the runs, the other medians in "
             "grey." if multi else "")
    return ("%s of every method, %s, on a log axis; the rug marks each plotted run's GNSS outages.%s %s" % (
        what[0].upper() + what[1:], over, bands, series_caption(len(series), n_total, n_saved))).strip()


def fig_trajectory(s, figdir, made):
    fig, ax = plt.subplots(figsize=(7, 7))
    gt = s.truth
    ax.plot(gt[:, 2], gt[:, 1], color="k", lw=2.0, label="truth")
    for a, b in s.outages:
        k = (gt[:, 0] >= a) & (gt[:, 0] < b)
        if k.any():
            ax.plot(gt[k, 2], gt[k, 1], color="0.6", lw=6, alpha=0.6, zorder=0)
    for m in method_order(s.methods):
        p = s.methods[m]
        ax.plot(p[:, 2], p[:, 1], lw=0.8 if is_ablation(m) else 1.2, ls="--" if is_ablation(m) else "-",
                color=color(m), label=name(m))
    by_status = {}
    for e in s.gnss:
        if "p_n_m" in e:
            by_status.setdefault(e.get("status", "fix"), []).append(e["p_n_m"])
    for st, pts in sorted(by_status.items()):
        pts = np.array(pts)
        ax.scatter(pts[:, 1], pts[:, 0], s=6, color=STATUS_COLORS.get(st, "m"), label="GNSS " + st, zorder=3)
    ax.plot([], [], color="0.6", lw=6, alpha=0.6, label="GNSS outage")
    ax.set_xlabel("east [m]")
    ax.set_ylabel("north [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="best")
    ax.set_title("Trajectory, run %s" % os.path.basename(s.dir))
    save(fig, figdir, "trajectory", made)


def metric_values(runs, method, metric):
    out = []
    for r in runs:
        m = r.get("methods", {}).get(method, {})
        if m.get("failed", 0):
            continue
        v = m.get(metric)
        if isinstance(v, (int, float)) and math.isfinite(v):
            out.append(float(v))
    return out


def fig_distributions(runs, figdir, made):
    methods = method_order({m for r in runs for m in r.get("methods", {})})
    metrics = [k for k in HEADLINE if any(metric_values(runs, m, k) for m in methods)]
    for metric in metrics:
        data = [(m, metric_values(runs, m, metric)) for m in methods]
        data = [(m, v) for m, v in data if v]
        if not data:
            continue
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4))
        ax1.boxplot([v for _, v in data], labels=[name(m) for m, _ in data], showfliers=True)
        for tick, (m, _) in zip(ax1.get_xticklabels(), data):
            tick.set_color(color(m))
        ax1.set_ylabel(metric)
        ax1.grid(alpha=0.3, axis="y")
        ax1.tick_params(axis="x", rotation=35, labelsize=7)
        plt.setp(ax1.get_xticklabels(), ha="right")
        for m, v in data:
            x = np.sort(v)
            ax2.step(x, np.arange(1, len(x) + 1) / len(x), where="post", label=name(m), color=color(m),
                     ls="--" if is_ablation(m) else "-", lw=0.9 if is_ablation(m) else 1.4)
        ax2.set_xlabel(metric)
        ax2.set_ylabel("fraction of runs")
        ax2.grid(alpha=0.3)
        ax2.legend(fontsize=8)
        if all(min(v) > 0 for _, v in data) and max(max(v) for _, v in data) / min(min(v) for _, v in data) > 50:
            ax1.set_yscale("log")
            ax2.set_xscale("log")
        fig.suptitle("%s over %d runs (failed runs excluded)" % (metric, len(runs)))
        save(fig, figdir, "dist_" + metric, made)


def is_num(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def levels_of(points, prm):
    """The values of one parameter in plot order: sorted numbers, else strings/booleans in sweep order."""
    vals = [p["params"][prm] for p in points if prm in p["params"]]
    if all(is_num(v) for v in vals):
        return sorted(set(vals))
    out = []
    for v in vals:
        if v not in out:
            out.append(v)
    return out


def label_of(v):
    return "%g" % v if is_num(v) else str(v).lower() if isinstance(v, bool) else str(v)


def fig_sweep(sweep, figdir, made, method="winta_gil"):
    params = sweep.get("params", [])
    points = sweep.get("points", [])
    if not params or not points:
        return
    metrics = sorted({k for p in points for mm in p.get("methods", {}).values() for k in mm})
    methods = method_order({m for p in points for m in p.get("methods", {})})
    if method not in methods and methods:
        method = methods[0]

    def mean_of(p, m, k):
        v = p.get("methods", {}).get(m, {}).get(k, {}).get("mean")
        return float(v) if isinstance(v, (int, float)) else np.nan

    if sweep.get("kind") == "grid":
        for k in metrics:
            if len(params) == 1:
                fig, ax = plt.subplots(figsize=(7, 4))
                lv = levels_of(points, params[0])
                numeric = all(is_num(v) for v in lv)
                for m in methods:
                    xs = np.array([(p["params"].get(params[0], np.nan) if numeric else
                                    lv.index(p["params"][params[0]]) if params[0] in p["params"] else np.nan)
                                   for p in points], dtype=float)
                    ys = np.array([mean_of(p, m, k) for p in points])
                    lo = np.array([(p["methods"].get(m, {}).get(k, {}).get("ci95") or [None, None])[0] for p in points],
                                  dtype=float)
                    hi = np.array([(p["methods"].get(m, {}).get(k, {}).get("ci95") or [None, None])[1] for p in points],
                                  dtype=float)
                    o = np.argsort(xs)
                    line, = ax.plot(xs[o], ys[o], marker="o", label=name(m), color=color(m),
                                    ls="--" if is_ablation(m) else "-")
                    ax.fill_between(xs[o], lo[o], hi[o], color=line.get_color(), alpha=0.2, lw=0)
                if not numeric:
                    ax.set_xticks(range(len(lv)), [label_of(v) for v in lv])
                ax.set_xlabel(params[0])
                ax.set_ylabel(k + " (mean, 95 % CI)")
                ax.grid(alpha=0.3)
                ax.legend(fontsize=8)
                save(fig, figdir, "sweep_" + k, made)
            else:
                a, b = params[0], params[1]
                xa = levels_of(points, a)
                xb = levels_of(points, b)
                z = np.full((len(xb), len(xa)), np.nan)
                for p in points:
                    if a in p["params"] and b in p["params"]:
                        z[xb.index(p["params"][b]), xa.index(p["params"][a])] = mean_of(p, method, k)
                fig, ax = plt.subplots(figsize=(6, 5))
                im = ax.imshow(z, origin="lower", aspect="auto", cmap="viridis")
                ax.set_xticks(range(len(xa)), [label_of(v) for v in xa], rotation=45)
                ax.set_yticks(range(len(xb)), [label_of(v) for v in xb])
                ax.set_xlabel(a)
                ax.set_ylabel(b)
                for i in range(len(xb)):
                    for j in range(len(xa)):
                        if np.isfinite(z[i, j]):
                            ax.text(j, i, "%.3g" % z[i, j], ha="center", va="center", color="w", fontsize=7)
                fig.colorbar(im, ax=ax, label="%s mean (%s)" % (k, name(method)))
                save(fig, figdir, "heatmap_" + k, made)
            # tornado for grids: range of the point means over each parameter's values
            spans = []
            for prm in params:
                groups = {}
                for p in points:
                    if prm in p["params"]:
                        groups.setdefault(json.dumps(p["params"][prm]), []).append(mean_of(p, method, k))
                means = [np.nanmean(v) for v in groups.values() if np.isfinite(v).any()]
                if means:
                    spans.append((prm, min(means), max(means)))
            if len(spans) > 1:
                spans.sort(key=lambda s: s[2] - s[1])
                fig, ax = plt.subplots(figsize=(7, 0.5 * len(spans) + 1.5))
                ax.barh([s[0] for s in spans], [s[2] - s[1] for s in spans], left=[s[1] for s in spans])
                ax.set_xlabel("%s mean over the parameter's values (%s)" % (k, name(method)))
                ax.grid(alpha=0.3, axis="x")
                save(fig, figdir, "tornado_" + k, made)
    sobol = sweep.get("sobol") or {}
    for k, per_method in sorted(sobol.items()):
        idx = per_method.get(method)
        if not idx:
            continue
        names = sorted(idx, key=lambda p: idx[p].get("ST") or 0.0)
        st = np.array([idx[p].get("ST") or 0.0 for p in names])
        s1 = np.array([idx[p].get("S1") or 0.0 for p in names])

        def err(key, vals):
            lo = np.array([(idx[p].get(key) or [None, None])[0] for p in names], dtype=float)
            hi = np.array([(idx[p].get(key) or [None, None])[1] for p in names], dtype=float)
            return np.nan_to_num(np.vstack([vals - lo, hi - vals]).clip(min=0))

        fig, ax = plt.subplots(figsize=(7, 0.5 * len(names) + 1.5))
        y = np.arange(len(names))
        ax.barh(y + 0.2, st, height=0.4, xerr=err("ST_ci", st), label="total $S_T$")
        ax.barh(y - 0.2, s1, height=0.4, xerr=err("S1_ci", s1), label="first-order $S_1$")
        ax.set_yticks(y, names)
        ax.set_xlabel("Sobol index of %s (%s), 95 %% bootstrap CI" % (k, name(method)))
        ax.grid(alpha=0.3, axis="x")
        ax.legend(fontsize=8)
        save(fig, figdir, "tornado_sobol_" + k, made)


