#!/usr/bin/python3
"""Consistency table of `winta mc` batch directories (issue 16): per analog and filter the mean NEES
over the runs (heading 1 dof, position 3 dof) against the two-sided 99 % chi2 bounds for the mean of n
runs, and the per-epoch check: the fraction of epochs whose mean over the runs is inside the 95 %
interval (summary.json nees_epochs, as winta computes it) and inside the 99 % interval (recomputed
here from nees_epochs.json: mean_k and M_k per epoch).

usage: nees_table.py DIR [DIR ...]   (each DIR a finished batch; its name is the analog's label)
"""
import json
import math
import os
import sys

METHODS = ["baseline", "gnss_ins", "winta_gil", "winta_gil_consistent"]


def chi2_cdf(x, k):
    """P(k/2, x/2): power series below the mean, continued fraction (Lentz) above."""
    a, y = 0.5 * k, 0.5 * x
    if y <= 0:
        return 0.0
    if y < a + 1:
        term = total = 1.0 / a
        n = 0
        while abs(term) > 1e-16 * abs(total):
            n += 1
            term *= y / (a + n)
            total += term
        return math.exp(a * math.log(y) - y - math.lgamma(a)) * total
    b, c, d = y + 1 - a, 1e300, 1.0 / (y + 1 - a)
    h = d
    for i in range(1, 10000):
        an = -i * (i - a)
        b += 2
        d = an * d + b
        d = 1e-300 if abs(d) < 1e-300 else d
        c = b + an / c
        c = 1e-300 if abs(c) < 1e-300 else c
        d = 1.0 / d
        h *= d * c
        if abs(d * c - 1) < 1e-16:
            break
    return 1.0 - math.exp(a * math.log(y) - y - math.lgamma(a)) * h


def chi2_quantile(p, k):
    lo, hi = 0.0, k + 20 * math.sqrt(2 * k) + 50
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if chi2_cdf(mid, k) < p else (lo, mid)
    return 0.5 * (lo + hi)


def bounds(dof, n, level):
    return chi2_quantile(0.5 * (1 - level), n * dof) / n, chi2_quantile(0.5 * (1 + level), n * dof) / n


def per_epoch_inside(q, dof, level):
    cache, inside = {}, 0
    for m, n in zip(q["mean"], q["runs"]):
        if n not in cache:
            cache[n] = bounds(dof, n, level)
        lo, hi = cache[n]
        inside += lo <= m <= hi
    return inside / len(q["mean"]) if q["mean"] else float("nan")


def fail(msg):
    sys.stderr.write("nees_table.py: %s\n" % msg)
    sys.exit(2)


def load(d, name, key):
    """DIR/name as JSON, or exit 2 naming the file: a batch of an older winta has no per-epoch NEES."""
    path = os.path.join(d, name)
    try:
        with open(path) as f:
            j = json.load(f)
    except (OSError, ValueError) as e:
        fail("%s: %s (expected a finished `winta mc` batch directory)" % (path, e))
    if key not in j:
        fail("%s: no '%s' (expected a batch of a winta with per-epoch NEES)" % (path, key))
    return j


def main():
    if len(sys.argv) < 2:
        fail("usage: nees_table.py DIR [DIR ...]")
    rows = []
    for d in sys.argv[1:]:
        s = load(d, "summary.json", "nees_epochs")
        nj = load(d, "nees_epochs.json", "methods")
        label = os.path.basename(os.path.normpath(d))
        for m in METHODS:
            cells = [label, m]
            for key, q, dof in (("heading_nees_mean", "heading", 1), ("position_nees_mean", "position", 3)):
                st = s["methods"].get(m, {}).get(key)
                pe = s.get("nees_epochs", {}).get("methods", {}).get(m, {}).get(q)
                if not st or not pe:
                    cells += ["--", "--"]
                    continue
                lo, hi = bounds(dof, st["n"], 0.99)
                verdict = "inside" if lo <= st["mean"] <= hi else ("**above**" if st["mean"] > hi else "**below**")
                cells.append("%.3f [%.3f, %.3f] %s (n %d)" % (st["mean"], lo, hi, verdict, st["n"]))
                f99 = per_epoch_inside(nj["methods"][m][q], dof, 0.99)
                cells.append("%.2f / %.2f (above %.2f), %d ep." % (pe["fraction_inside"], f99, pe["fraction_above"],
                                                                  pe["epochs"]))
            rows.append(cells)
    print("| analog | filter | heading NEES mean [99 % bounds] | heading per-epoch inside 95 / 99 % | "
          "position NEES mean [99 % bounds] | position per-epoch inside 95 / 99 % |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        print("| " + " | ".join(r) + " |")


if __name__ == "__main__":
    sys.exit(main())
