#!/usr/bin/env python3
"""Effect of one realism knob per batch on the heading RMSE, paired per run against the batch with
every knob off (same master seed, so run i has the same seed and draws in every batch).

usage: realism_table.py OFF_DIR LABEL=DIR [LABEL=DIR ...]   (DIRs are `winta mc` output directories)
Prints a Markdown table: per knob and method, the mean heading RMSE and the mean paired difference
to OFF with its 95 % t interval and the Wilcoxon signed-rank p (two-sided).
"""
import json
import math
import sys

from scipy import stats

METHODS = ["baseline", "winta_gil", "gnss_ins"]
METRICS = [("heading_rmse_deg", "heading RMSE, whole run"), ("startup_heading_rmse_deg", "startup heading RMSE"),
           ("recovery_heading_rmse_deg", "recovery heading RMSE")]


def load(directory):
    runs = {}
    with open(f"{directory}/runs.jsonl") as f:
        for line in f:
            r = json.loads(line)
            runs[r["run"]] = r
    return runs


def value(run, method, metric):
    v = run["methods"].get(method, {}).get(metric)
    return None if v is None or (isinstance(v, float) and math.isnan(v)) else v


def paired(off, on, method, metric):
    a, b = [], []
    for k, r in on.items():
        x, y = value(off.get(k, {"methods": {}}), method, metric), value(r, method, metric)
        if x is not None and y is not None:
            a.append(x)
            b.append(y)
    n = len(a)
    d = [y - x for x, y in zip(a, b)]
    mean_on = sum(b) / n
    mean_d = sum(d) / n
    sd = math.sqrt(sum((x - mean_d) ** 2 for x in d) / (n - 1)) if n > 1 else float("nan")
    half = stats.t.ppf(0.975, n - 1) * sd / math.sqrt(n) if n > 1 else float("nan")
    p = stats.wilcoxon(d).pvalue if n > 1 and any(abs(x) > 0 for x in d) else 1.0
    return n, mean_on, mean_d, half, p


def main(argv):
    off = load(argv[1])
    batches = [("off", off)] + [(a.split("=", 1)[0], load(a.split("=", 1)[1])) for a in argv[2:]]
    for metric, title in METRICS:
        print(f"\n{title} (`{metric}`) [deg]: mean over the runs; Δ = mean paired difference to `off` ± 95 % t interval; p = Wilcoxon\n")
        print("| knob | " + " | ".join(METHODS) + " |")
        print("|---|" + "---|" * len(METHODS))
        for label, runs in batches:
            cells = []
            for m in METHODS:
                n, mean_on, mean_d, half, p = paired(off, runs, m, metric)
                cells.append(f"{mean_on:.3f}" if label == "off" else f"{mean_on:.3f} (Δ {mean_d:+.3f} ± {half:.3f}, p {p:.2g})")
            print(f"| {label} | " + " | ".join(cells) + " |")
        print(f"\nruns per batch: {len(off)}")


if __name__ == "__main__":
    main(sys.argv)
