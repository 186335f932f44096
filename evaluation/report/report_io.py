"""Inputs of report.py: results directory readers (JSON, runs.jsonl, TUM, per-run series)."""
import json
import math
import os
import sys

import numpy as np


def _load_labels():
    """Display names and roles: evaluation/method_labels.json, the file the C++ tables embed."""
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "method_labels.json")
    with open(path) as f:
        methods = json.load(f)["methods"]
    return {m["id"]: m["label"] for m in methods}, {m["id"]: m["role"] for m in methods}, [m["id"] for m in methods]


DISPLAY, ROLE, ORDER = _load_labels()
# one colour per method, the same in every figure (tab10 order; ablations in muted tones)
COLORS = {"winta_gil": "#d62728", "winta_gil_consistent": "#9467bd", "baseline": "#1f77b4", "gnss_ins": "#2ca02c",
          "lio_only": "#ff7f0e", "gnss_only": "#8c564b", "no_imu_comp": "#7f7f7f", "no_quality_filter": "#bcbd22",
          "half_weight": "#17becf"}
STATUS_COLORS = {"fix": "lime", "float": "gold", "dgps": "cyan", "single": "red",
                 "none": "black"}
HEADLINE = ["heading_rmse_deg", "position_rmse_m", "startup_heading_rmse_deg", "recovery_heading_rmse_deg",
            "recovery_position_rmse_m", "convergence_time_s"]


def name(m):
    return DISPLAY.get(m, m)


def color(m):
    return COLORS.get(m, "#e377c2")


def is_ablation(m):
    return ROLE.get(m) == "ablation"


def method_order(methods):
    return sorted(methods, key=lambda m: (ORDER.index(m) if m in ORDER else len(ORDER), m))


def warn(msg):
    print("report.py: " + msg, file=sys.stderr)



# ---------------------------------------------------------------- inputs

def load_json(path):
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def load_runs(path):
    runs = []
    if not os.path.exists(path):
        return runs
    with open(path) as f:
        for i, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                continue
            try:
                runs.append(json.loads(line))
            except json.JSONDecodeError as e:
                warn("%s:%d: skipped (%s)" % (path, i, e))
    runs.sort(key=lambda r: r.get("run", 0))
    return runs


def load_tum(path):
    rows = []
    with open(path) as f:
        for line in f:
            if not line.strip() or line.startswith("#"):
                continue
            v = line.split()
            if len(v) >= 8:
                rows.append([float(x) for x in v[:8]])
    return np.array(rows).reshape(-1, 8)


def yaw_of(q_xyzw):
    x, y, z, w = q_xyzw[:, 0], q_xyzw[:, 1], q_xyzw[:, 2], q_xyzw[:, 3]
    return np.arctan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def wrap_deg(a):
    return (a + 180.0) % 360.0 - 180.0


def load_gnss(path):
    out = []
    if not os.path.exists(path):
        return out
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line:
                try:
                    out.append(json.loads(line))
                except json.JSONDecodeError:
                    pass
    return out


def outages_from_gnss(gnss, rate_hz=1.0, gap_factor=1.5):
    """Same rule as evaluation/gnss_outages.h (min status = fix, leading stretch skipped)."""
    period, out = 1.0 / rate_hz, []
    last_good, bad_start = None, None
    for e in gnss:
        t, good = e["t_s"], e.get("status", "fix") == "fix"
        gap = last_good is not None and t - last_good > gap_factor * period
        if good:
            if bad_start is not None:
                out.append((bad_start, t))
                bad_start = None
            elif gap:
                out.append((last_good + period, t))
            last_good = t
        elif bad_start is None and last_good is not None:
            bad_start = last_good + period if gap else t
    if bad_start is not None:
        out.append((bad_start, math.inf))
    return out


# .tum files that are not a method's estimate in n: the truth, and the LIO in its own level frame
# (a `winta run` directory's lio.tum)
NOT_METHODS = {"truth", "lio"}


class Series:
    def __init__(self, run_dir, meta=None):
        self.dir = run_dir
        self.meta = meta if meta is not None else (load_json(os.path.join(run_dir, "meta.json")) or {})
        self.truth = load_tum(os.path.join(run_dir, "truth.tum"))
        self.methods = {}
        for fn in sorted(os.listdir(run_dir)):
            if fn.endswith(".tum") and fn[:-4] not in NOT_METHODS:
                try:
                    self.methods[fn[:-4]] = load_tum(os.path.join(run_dir, fn))
                except (OSError, ValueError) as e:
                    warn("%s: %s" % (fn, e))
        self.gnss = load_gnss(os.path.join(run_dir, "gnss.jsonl"))
        # events.jsonl (winta mc writes it beside the series; winta run beside its .tum files)
        self.events = load_gnss(os.path.join(run_dir, "events.jsonl"))
        if "gnss_outages_s" in self.meta:
            self.outages = [(a, math.inf if b is None else b) for a, b in self.meta["gnss_outages_s"]]
        else:
            self.outages = outages_from_gnss(self.gnss)
        self.onset = float(self.meta.get("motion_onset_s", self.truth[0, 0] if len(self.truth) else 0.0))
        self.position_only = set(self.meta.get("position_only", ["gnss_only"]))

    def heading_error_deg(self, method):
        est, gt = self.methods[method], self.truth
        t = est[:, 0]
        keep = (t >= gt[0, 0]) & (t <= gt[-1, 0])
        t = t[keep]
        yaw_gt = np.unwrap(yaw_of(gt[:, 4:8]))
        yaw_gt_t = np.interp(t, gt[:, 0], yaw_gt)
        err = wrap_deg(np.degrees(yaw_of(est[keep, 4:8]) - yaw_gt_t))
        return t - self.onset, err

    def position_error_m(self, method):
        est, gt = self.methods[method], self.truth
        t = est[:, 0]
        keep = (t >= gt[0, 0]) & (t <= gt[-1, 0])
        t = t[keep]
        p_gt = np.stack([np.interp(t, gt[:, 0], gt[:, k]) for k in (1, 2, 3)], axis=1)
        return t - self.onset, np.linalg.norm(est[keep, 1:4] - p_gt, axis=1)


def load_series(d, max_runs):
    root = os.path.join(d, "series")
    out = []
    if not os.path.isdir(root):
        return out
    for run in sorted(os.listdir(root), key=lambda s: (len(s), s))[:max_runs]:
        p = os.path.join(root, run)
        if os.path.isdir(p) and os.path.exists(os.path.join(p, "truth.tum")):
            try:
                out.append(Series(p))
            except Exception as e:  # noqa: BLE001 - a broken run must not stop the report
                warn("series %s skipped: %s" % (p, e))
    return out




def load_run_dir(d):
    """A `winta run` directory (truth.tum, <method>.tum, events.jsonl, metrics.json beside each other)
    as one series run and its run record; ([], []) for any other directory."""
    if not os.path.exists(os.path.join(d, "truth.tum")):
        return [], []
    m = load_json(os.path.join(d, "metrics.json")) or {}
    run = m.get("run", {})
    meta = {k: run[k] for k in ("gnss_outages_s", "motion_onset_s") if k in run}
    name_ = os.path.basename(os.path.abspath(d))
    records = [{"run": name_, "methods": m["methods"]}] if isinstance(m.get("methods"), dict) else []
    return [Series(d, meta=meta)], records
