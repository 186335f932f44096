"""What WinTA-GIL decided: per-run timeline from events.jsonl, per-batch counts from runs.jsonl.

events.jsonl (estimator/winta/winta_gil.cpp): every evaluated window logs a "trigger" event with an
"accept" value (note "<cause>: accept" or "<cause>: reject <reason>"); a window the trigger accepted
ends either in a "reject" event (note "<reason>" or "align_failed: <message>") or in a "heading_obs"
event (values.sigma_deg = the sigma of the injection, values.filter_sigma_deg = the filter's yaw
sigma before it). runs.jsonl holds the counts: winta_windows, winta_injections,
winta_rejections_<reason>.
"""
import math
import os

import matplotlib.pyplot as plt
import numpy as np

from report_io import color, method_order, name

# one colour per refusal reason in both figures (the reasons of estimator/winta/winta_decisions.h),
# none of them a method's colour
REASONS = ["lio_missing", "too_few_epochs", "sigma_bar_above_tau", "not_moving", "speed_mismatch", "eta_below_tau",
           "align_failed", "residual_too_large", "half_window_unsolvable", "yaw_variation", "not_informative"]
_REASON_PALETTE = ["#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02", "#a6761d", "#666666",
                   "#fb9a99", "#b2df8a", "#fdbf6f"]


def reason_color(r):
    return _REASON_PALETTE[REASONS.index(r)] if r in REASONS else "#cab2d6"


WINTA_METHODS = ["winta_gil", "winta_gil_consistent", "no_imu_comp", "no_quality_filter", "half_weight"]


def refusal_reason(e):
    note = e.get("note", "")
    if e.get("kind") == "trigger":
        return note.split("reject ", 1)[1].strip() if "reject " in note else "trigger"
    return note.split(":", 1)[0].strip() or "unknown"


def decisions_of(events, method):
    """Windows, injections (t, sigma, filter sigma) and refusals by reason of one method's events."""
    out = {"windows": [], "injections": [], "refusals": {}}
    for e in events:
        if e.get("method") != method:
            continue
        kind, v, t = e.get("kind"), e.get("values", {}), e.get("t_s")
        if not isinstance(t, (int, float)):
            continue
        if kind == "trigger" and "accept" in v:
            out["windows"].append(t)
            if not v.get("accept"):
                out["refusals"].setdefault(refusal_reason(e), []).append(t)
        elif kind == "reject":
            out["refusals"].setdefault(refusal_reason(e), []).append(t)
        elif kind == "heading_obs":
            out["injections"].append((t, v.get("sigma_deg"), v.get("filter_sigma_deg")))
    return out


def representative(series, runs, method="winta_gil"):
    """The series run with events whose WinTA-GIL heading RMSE is the median of those runs."""
    with_events = [s for s in series if any(e.get("method") == method for e in s.events)]
    if not with_events:
        return None
    rmse = {str(r.get("run")): r.get("methods", {}).get(method, {}).get("heading_rmse_deg") for r in runs}
    scored = [(rmse.get(os.path.basename(s.dir)), s) for s in with_events]
    scored = [(v, s) for v, s in scored if isinstance(v, (int, float)) and math.isfinite(v)]
    if not scored:
        return with_events[0]
    scored.sort(key=lambda vs: vs[0])
    return scored[len(scored) // 2][1]


def fig_timeline(s, figdir, made, save, method="winta_gil", chosen=True):
    d = decisions_of(s.events, method)
    if not d["windows"]:
        return None
    on = s.onset
    reasons = sorted(d["refusals"], key=lambda r: -len(d["refusals"][r]))
    fig, (ax_e, ax_s, ax_r) = plt.subplots(3, 1, figsize=(9, 6.5 + 0.18 * len(reasons)), sharex=True,
                                           gridspec_kw={"height_ratios": [3, 2, 1.2 + 0.35 * len(reasons)],
                                                        "hspace": 0.08})
    for m in ("baseline", method):
        if m in s.methods and m not in s.position_only:
            t, e = s.heading_error_deg(m)
            ax_e.plot(t, np.maximum(np.abs(e), 1e-4), color=color(m), lw=1.2, label=name(m))
    ax_e.set_yscale("log")
    ax_e.set_ylabel("|heading error| [deg]")
    ax_e.legend(fontsize=7, loc="upper right")
    inj = [(t - on, sg, fs) for t, sg, fs in d["injections"] if isinstance(sg, (int, float))]
    if inj:
        ti = [x[0] for x in inj]
        ax_s.plot(ti, [x[1] for x in inj], "o", ms=4, color=color(method),
                  label="σψ of the injection (as used in the EKF update)")
        fs = [(x[0], x[2]) for x in inj if isinstance(x[2], (int, float))]
        if fs:
            ax_s.plot([x[0] for x in fs], [x[1] for x in fs], "_", ms=9, mew=1.5, color="k",
                      label="filter yaw σ before")
        for t in ti:
            ax_e.axvline(t, color=color(method), lw=0.8, ls=":", alpha=0.8)
        ax_s.set_yscale("log")
        ax_s.legend(fontsize=7, loc="upper right")
    ax_s.set_ylabel("sigma [deg]")
    rows = [("windows evaluated", [t - on for t in d["windows"]], "0.3"),
            ("injected", [x[0] for x in inj], color(method))]
    rows += [("refused: " + r, [t - on for t in d["refusals"][r]], reason_color(r)) for r in reasons]
    for i, (label, ts, c) in enumerate(rows):
        y = len(rows) - 1 - i
        ax_r.plot(ts, [y] * len(ts), "|", ms=8, mew=1.2, color=c)
    ax_r.set_yticks(range(len(rows)), ["%s (%d)" % (label, len(ts)) for label, ts, _ in reversed(rows)], fontsize=7)
    ax_r.set_ylim(-0.7, len(rows) - 0.3)
    ax_r.set_xlabel("time since motion onset [s]")
    for ax in (ax_e, ax_s, ax_r):
        ax.grid(alpha=0.3)
        for a, b in s.outages:
            ax.axvspan(a - on, (b if math.isfinite(b) else s.truth[-1, 0]) - on, color="0.88", zorder=0, lw=0)
    ax_e.set_title("%s decisions in run %s (grey: GNSS outage)" % (name(method), os.path.basename(s.dir)), fontsize=10)
    save(fig, figdir, "winta_decisions_timeline", made)
    why = " (the run with the median %s heading RMSE among the runs with saved series)" % name(method) if chosen else ""
    return ("%s in run %s%s: "
            "%d windows evaluated, %d injected, %d refused (%s). Top: |heading error| of %s and %s; middle: the "
            "sigma of each injection and the filter's yaw sigma before it; bottom: every decision in time." % (
                name(method), os.path.basename(s.dir), why, len(d["windows"]), len(inj),
                sum(len(v) for v in d["refusals"].values()),
                ", ".join("%s %d" % (r, len(d["refusals"][r])) for r in reasons) or "none", name("baseline"),
                name(method)))


def batch_counts(runs):
    """method -> {"runs": n, "windows": mean, "injections": mean, "refusals": {reason: mean}} per run."""
    out = {}
    for m in method_order({m for r in runs for m in r.get("methods", {}) if m in WINTA_METHODS}):
        vals = [r["methods"][m] for r in runs if m in r.get("methods", {}) and not r["methods"][m].get("failed", 0)
                and isinstance(r["methods"][m].get("winta_windows"), (int, float))]
        if not vals:
            continue
        reasons = sorted({k[len("winta_rejections_"):] for v in vals for k in v if k.startswith("winta_rejections_")})
        mean = lambda k: float(np.mean([v.get(k) or 0.0 for v in vals]))  # noqa: E731
        out[m] = {"runs": len(vals), "windows": mean("winta_windows"), "injections": mean("winta_injections"),
                  "refusals": {r: mean("winta_rejections_" + r) for r in reasons if mean("winta_rejections_" + r) > 0}}
    return out


def fig_batch_counts(counts, figdir, made, save):
    if not counts:
        return None
    methods = list(counts)
    reasons = sorted({r for c in counts.values() for r in c["refusals"]},
                     key=lambda r: -sum(c["refusals"].get(r, 0.0) for c in counts.values()))
    fig, ax = plt.subplots(figsize=(10, 1.6 + 0.55 * len(methods)))
    y = np.arange(len(methods))[::-1]
    left = np.zeros(len(methods))
    inj = np.array([counts[m]["injections"] for m in methods])
    ax.barh(y, inj, color=[color(m) for m in methods], label="injected (method colour)", edgecolor="k", lw=0.4)
    left += inj
    for r in reasons:
        v = np.array([counts[m]["refusals"].get(r, 0.0) for m in methods])
        ax.barh(y, v, left=left, color=reason_color(r), hatch="//", edgecolor="w", label="refused: " + r, lw=0)
        left += v
    for yi, m in zip(y, methods):
        ax.text(left[list(methods).index(m)], yi, "  %.1f windows" % counts[m]["windows"], va="center", fontsize=7)
    ax.set_yticks(y, [name(m) for m in methods], fontsize=8)
    ax.set_xlabel("mean per run (windows evaluated = injected + refused)")
    ax.set_xlim(0, 1.2 * max(left.max(), 1.0))
    ax.grid(alpha=0.3, axis="x")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    ax.set_title("WinTA-GIL decisions per run, over %d runs" % max(c["runs"] for c in counts.values()), fontsize=10)
    save(fig, figdir, "winta_decisions_batch", made)
    return "Mean number of windows per run that each WinTA-GIL variant injected or refused, by reason (runs.jsonl)."


def counts_table(counts):
    """Rows for the page: method, runs, windows, injections, refusals by reason (means per run)."""
    reasons = sorted({r for c in counts.values() for r in c["refusals"]})
    header = ["method", "runs", "windows", "injected"] + ["refused: " + r for r in reasons]
    rows = [[name(m), str(c["runs"]), "%.1f" % c["windows"], "%.1f" % c["injections"]] +
            ["%.1f" % c["refusals"].get(r, 0.0) for r in reasons] for m, c in counts.items()]
    return header, rows
