"""Per-epoch NEES of report.py: from DIR/nees_epochs.json (evaluation/nees_epochs_summary.h), one
figure per method with its mean NEES over the runs at each epoch against the chi2(M dof)/M interval
(heading 1 dof, position 3 dof), and the table of the fractions of epochs inside it."""
import math

import matplotlib.pyplot as plt
import numpy as np

from report_io import color, method_order, name

QUANTITIES = (("heading", "heading NEES (1 dof)"), ("position", "position NEES (3 dof)"))


def pct(v):
    return "--" if not isinstance(v, (int, float)) or not math.isfinite(v) else "%.0f %%" % (100.0 * v)


def has_epochs(q):
    return bool(q) and q.get("epochs", 0) > 0 and len(q.get("mean", [])) == q["epochs"]


def fig_nees_epochs(nees, figdir, made, save):
    """One figure per method: a panel per quantity with the mean NEES (log axis), the interval as a
    band and the dof as a dashed line. Returns [(stem, caption)]."""
    out = []
    level = nees.get("level", 0.95)
    for m in method_order(nees.get("methods", {}).keys()):
        qs = [(k, label, nees["methods"][m].get(k)) for k, label in QUANTITIES]
        qs = [(k, label, q) for k, label, q in qs if has_epochs(q)]
        if not qs:
            continue
        fig, axes = plt.subplots(1, len(qs), figsize=(5.2 * len(qs), 3.4), squeeze=False)
        notes = []
        for ax, (k, label, q) in zip(axes[0], qs):
            t, mean, lo, hi = (np.asarray(q[x], dtype=float) for x in ("t_s", "mean", "lo", "hi"))
            ax.fill_between(t, lo, hi, step="mid", color="0.82", lw=0, label="%.0f %% interval" % (100 * level))
            ax.plot(t, mean, color=color(m), lw=1.0, label="mean over runs")
            ax.axhline(q["dof"], color="k", ls="--", lw=0.8, label="dof")
            ax.set_yscale("log")
            ax.set_xlabel("time [s]")
            ax.set_ylabel(label)
            ax.grid(alpha=0.3)
            ax.set_title("%s of %d epochs inside, %s above" % (pct(q.get("fraction_inside")), q["epochs"],
                                                             pct(q.get("fraction_above"))), fontsize=9)
            notes.append("%s: %s of the epochs inside (%s above, optimistic), time mean %.3g, %d runs" % (
                label, pct(q.get("fraction_inside")), pct(q.get("fraction_above")), q.get("mean_over_epochs") or math.nan,
                q.get("n_runs", max(q.get("runs", [0])))))
        axes[0][0].legend(fontsize=7, loc="upper right")
        fig.suptitle("%s: per-epoch NEES over the runs" % name(m), fontsize=10)
        fig.tight_layout()
        stem = "nees_epochs_" + m
        save(fig, figdir, stem, made)
        out.append((stem, "Mean NEES over the M runs present at each epoch (every %g s) against chi2(M dof)/M at "
                          "%.0f %% (ov_eval style; a consistent filter is inside at about %.0f %% of the epochs). %s."
                    % (nees.get("period_s", 0.1), 100 * level, 100 * level, "; ".join(notes))))
    return out


def nees_table(summary_nees):
    """Page block: per method the fraction of epochs inside, heading and position (summary.json's nees_epochs)."""
    methods = summary_nees.get("methods", {})
    rows = []
    for m in method_order(methods.keys()):
        cells = []
        for k, _ in QUANTITIES:
            q = methods[m].get(k)
            cells.append("--" if not q or not q.get("epochs") else "%s (%s above), %d epochs" % (
                pct(q.get("fraction_inside")), pct(q.get("fraction_above")), q["epochs"]))
        rows.append([name(m)] + cells)
    if not rows:
        return []
    level = summary_nees.get("level", 0.95)
    return [("h2", "Per-epoch NEES: fraction of epochs inside the %.0f %% interval" % (100 * level)),
            ("table", ["method", "heading (1 dof)", "position (3 dof)"], rows),
            ("p", "Mean NEES over the runs at each epoch against chi2(M dof)/M of the M runs there; above = "
                  "optimistic (the filter claims less error than it makes). Runs with series: %s; without: %s."
                  % (summary_nees.get("runs", "?"), summary_nees.get("runs_without_series", "?")))]
