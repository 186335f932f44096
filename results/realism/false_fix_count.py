#!/usr/bin/env python3
"""False fixes in a `winta mc` batch, from the runs whose series are kept (series/<i>/gnss.jsonl):
the epochs whose position differs from the same run of the batch with false fixes off (every other
GNSS error is the same number with them on or off, tests/sim/gnss/false_fix_test.cpp).

usage: false_fix_count.py OFF_DIR ON_DIR
"""
import glob
import json
import math
import os
import sys


def epochs(path):
    with open(path) as f:
        return {round(r["t_s"], 6): r for r in map(json.loads, f)}


def main(off_dir, on_dir):
    total_epochs = onsets = biased = 0
    mags = []
    for on_path in sorted(glob.glob(f"{on_dir}/series/*/gnss.jsonl")):
        run = os.path.basename(os.path.dirname(on_path))
        off, on = epochs(f"{off_dir}/series/{run}/gnss.jsonl"), epochs(on_path)
        prev = None
        for t in sorted(on):
            total_epochs += 1
            d = [a - b for a, b in zip(on[t]["p_n_m"], off[t]["p_n_m"])] if t in off else [0, 0, 0]
            if any(abs(x) > 1e-9 for x in d):
                biased += 1
                assert on[t]["status"] == "fix", "a false fix is flagged FIX"
                if prev is None or max(abs(a - b) for a, b in zip(d, prev)) > 1e-6:
                    onsets += 1
                    mags.append(math.sqrt(sum(x * x for x in d)))
                prev = d
            else:
                prev = None
    runs = len(glob.glob(f"{on_dir}/series/*/gnss.jsonl"))
    print(f"{runs} runs, {total_epochs} epochs: {onsets} false fixes, {biased} biased epochs flagged FIX, "
          f"error magnitudes {', '.join(f'{m:.3f}' for m in mags[:12])}{' ...' if len(mags) > 12 else ''} m")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
