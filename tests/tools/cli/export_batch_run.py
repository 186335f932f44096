#!/usr/bin/python3
"""`winta export --batch-run I` exports run I of `winta mc` (ctest cli_export_batch_run): its truth
is the truth `winta run --batch-run I` writes (same seed, same monte_carlo.vary draws: positions and
attitudes equal row by row, the export's clock shifted by its GPS seconds of week), and it differs
from `--seed` with run I's seed alone (which skips the vary draws), so the flag is not a no-op.

usage: export_batch_run.py WINTA_BINARY SCENARIO [--keep]
"""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "support"))
from cli_test_support import cleanup, report  # noqa: E402

SHORT = ["--set", "duration_s=75"]
RUN = "3"


def winta(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if p.returncode != 0:
        raise RuntimeError("%s: exit %d: %s" % (" ".join(cmd), p.returncode, p.stderr.decode()[-400:]))
    return p.stdout.decode()


def rows(path):
    with open(path) as f:
        return [[float(x) for x in line.split()[:8]] for line in f if line.strip() and not line.startswith("#")]


SOW0 = 100000.0  # the export's default --gps-sow: its clock is simulation time + SOW0


def on_run_clock(export_rows, run_rows):
    """The export's rows at the run's epochs (the export writes truth at the IMU rate, run at its own)."""
    by_time = {round(r[0] - SOW0, 6): r for r in export_rows}
    return [by_time.get(round(r[0], 6)) for r in run_rows]


def max_pose_diff(a, b):
    return max(max(abs(x - y) for x, y in zip(ra[1:], rb[1:])) for ra, rb in zip(a, b))


def main():
    exe, scenario = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    tmp = tempfile.mkdtemp(prefix="winta_export_batch_")
    fails = []
    try:
        run_dir, exp_dir, seed_dir = (os.path.join(tmp, n) for n in ("run", "export", "export_seed"))
        out = winta([exe, "run", scenario, "--batch-run", RUN, "--out", run_dir] + SHORT)
        seed = out.split("seed ")[1].split(",")[0]
        winta([exe, "export", scenario, "--batch-run", RUN, "--no-lidar", "--out", exp_dir] + SHORT)
        winta([exe, "export", scenario, "--seed", seed, "--no-lidar", "--out", seed_dir] + SHORT)
        truth_run = rows(os.path.join(run_dir, "truth.tum"))
        truth_exp = on_run_clock(rows(os.path.join(exp_dir, "truth.tum")), truth_run)
        truth_seed = on_run_clock(rows(os.path.join(seed_dir, "truth.tum")), truth_run)
        missing = sum(r is None for r in truth_exp + truth_seed)
        if len(truth_run) < 100 or missing:
            fails.append("truth rows: run %d, %d of the run's epochs missing in the exports" % (len(truth_run), missing))
        else:
            d = max_pose_diff(truth_run, truth_exp)
            print("batch run %s (seed %s): export vs run truth, largest difference %.3g" % (RUN, seed, d))
            if d > 1e-9:
                fails.append("export --batch-run truth differs from run --batch-run by %.3g" % d)
            d_seed = max_pose_diff(truth_run, truth_seed)
            print("export --seed %s (no vary draws) vs run: largest difference %.3g" % (seed, d_seed))
            if not d_seed > 1e-3:
                fails.append("export --seed equals --batch-run (%.3g): the vary draws are not applied" % d_seed)
        p = subprocess.run([exe, "export", scenario, "--batch-run", RUN, "--seed", "1", "--out", os.path.join(tmp, "x")],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        if p.returncode == 0:
            fails.append("--batch-run with --seed accepted")
    except (RuntimeError, IndexError, ValueError) as e:
        fails.append("error: %r" % e)
    finally:
        cleanup(tmp, "--keep" in sys.argv)
    return report(fails, "export --batch-run %s is run %s of the batch" % (RUN, RUN))


if __name__ == "__main__":
    sys.exit(main())
