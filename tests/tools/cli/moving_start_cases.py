#!/usr/bin/python3
"""Starts in motion that broke the fused filters (issue 23, ctest cli_moving_start_cases): three
runs of the seq003 moving batch (`--batch-run I --set route.static_start_s=0`, the scenario's own
master seed), each with a known failure of the LIO at the start (results/moving_start/README.md):
  * run 7: the LIO's velocity swings by +-2 m/s for ~2 s after its refuted standstill;
  * run 41: the LIO's yaw turns 0.7 -> 8.8 deg against its own prediction while its positions stay
    consistent (a settling test on the position alone lets it through);
  * run 88: the LIO loses its map at ~20 s and never settles again.
With the guards on (the defaults: `estimator.lio_skip_settling`, `estimator.lio_velocity_nis_gate`)
it asserts that no method fusing the LIO diverges and that each one's heading RMSE is within 2x
gnss_ins's on the same run, that the LIO flagged its transient (lio_settling_s > 0; never settled
in run 88) and that the fused methods skipped those samples. Run 88 also with the settling skip
off: the velocity gate alone must keep the Baseline from diverging, rejecting the lost LIO.
With the guards off it asserts the known failures they exist for (runs 7 and 88 diverge; run 41's
Baseline heading RMSE more than doubles), so the cases keep exercising the guards.

usage: moving_start_cases.py WINTA_BINARY SCENARIO [--keep]
"""
import json
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "support"))
from cli_test_support import cleanup, report  # noqa: E402

FUSED_LIO = ["baseline", "winta_gil", "winta_gil_consistent"]
GUARDS_OFF = ["--set", "estimator.lio_skip_settling=false", "--set", "estimator.lio_velocity_nis_gate=0"]
RUNS = [7, 41, 88]
NEVER_SETTLES = {88}
DIVERGES_UNGUARDED = {7, 88}


def run(winta, scenario, index, out, extra):
    cmd = [winta, "run", scenario, "--batch-run", str(index), "--set", "route.static_start_s=0",
           "--out", out, "--force"] + extra
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if p.returncode != 0:
        raise RuntimeError("%s: exit %d: %s" % (" ".join(cmd), p.returncode, p.stderr.decode()[-400:]))
    with open(os.path.join(out, "metrics.json")) as f:
        metrics = json.load(f)["methods"]
    summaries = {}
    with open(os.path.join(out, "events.jsonl")) as f:
        for line in f:
            e = json.loads(line)
            if e["kind"] == "summary":
                summaries[e["method"]] = e["values"]
    return metrics, summaries


def check_guarded(i, m, s, fails):
    ref = m["gnss_ins"]["heading_rmse_deg"]
    for name in ["gnss_ins"] + FUSED_LIO:
        if m[name].get("failed") or m[name].get("diverged") != 0.0:
            fails.append("run %d: %s failed or diverged: %s" % (i, name, m[name]))
    for name in FUSED_LIO:
        h = m[name]["heading_rmse_deg"]
        print("run %d %-22s heading RMSE %.3f deg (gnss_ins %.3f)" % (i, name, h, ref))
        if not h <= 2.0 * ref:
            fails.append("run %d: %s heading RMSE %.3f > 2 x gnss_ins %.3f" % (i, name, h, ref))
        if not s[name]["lio_settling_skipped"] > 0:
            fails.append("run %d: %s skipped no settling LIO sample" % (i, name))
    settle = m["lio_only"].get("lio_settling_s")
    finite = isinstance(settle, (int, float)) and math.isfinite(settle)
    print("run %d lio_only settling %s" % (i, settle))
    if i in NEVER_SETTLES and finite:
        fails.append("run %d: the lost LIO settled (lio_settling_s %s)" % (i, settle))
    if i not in NEVER_SETTLES and not (finite and settle > 0):
        fails.append("run %d: lio_settling_s %s, expected a finite time > 0" % (i, settle))


def check_gate_alone(i, m, s, fails):
    b = m["baseline"]
    print("run %d gate alone: baseline heading RMSE %.3f deg, %d LIO updates rejected" %
          (i, b["heading_rmse_deg"], s["baseline"]["lio_rejected"]))
    if b.get("failed") or b["diverged"] != 0.0:
        fails.append("run %d: with the gate alone the baseline failed or diverged: %s" % (i, b))
    if not s["baseline"]["lio_rejected"] > 0:
        fails.append("run %d: the gate rejected no update of the lost LIO" % i)


def check_unguarded(i, m, guarded, fails):
    b = m["baseline"]
    print("run %d unguarded baseline heading RMSE %.3f deg, diverged %s" % (i, b["heading_rmse_deg"], b["diverged"]))
    if i in DIVERGES_UNGUARDED and b["diverged"] != 1.0:
        fails.append("run %d: unguarded baseline no longer diverges: %s" % (i, b))
    if not b["heading_rmse_deg"] > 2.0 * guarded["baseline"]["heading_rmse_deg"]:
        fails.append("run %d: unguarded baseline %.3f not worse than 2 x guarded %.3f" %
                     (i, b["heading_rmse_deg"], guarded["baseline"]["heading_rmse_deg"]))


def main():
    winta, scenario = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    keep = "--keep" in sys.argv
    tmp = tempfile.mkdtemp(prefix="winta_moving_start_")
    fails = []
    try:
        for i in RUNS:
            m, s = run(winta, scenario, i, os.path.join(tmp, "run%d" % i), [])
            check_guarded(i, m, s, fails)
            if i in NEVER_SETTLES:
                g, gs = run(winta, scenario, i, os.path.join(tmp, "run%d_gate" % i), GUARDS_OFF[:2])
                check_gate_alone(i, g, gs, fails)
            u, _ = run(winta, scenario, i, os.path.join(tmp, "run%d_unguarded" % i), GUARDS_OFF)
            check_unguarded(i, u, m, fails)
    except (RuntimeError, KeyError, TypeError, ValueError) as e:
        fails.append("error: %r" % e)
    finally:
        cleanup(tmp, keep)
    return report(fails, "moving-start cases: the guards hold in %d runs and are needed in each" % len(RUNS))


if __name__ == "__main__":
    sys.exit(main())
