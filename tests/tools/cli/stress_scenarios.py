#!/usr/bin/python3
"""Hostile scenarios (issue 9, ctest cli_stress_scenarios): runs each scenarios/stress/*.json with
`winta run` and asserts
  * exit 0,
  * metrics.json parses without NaN/Infinity literals; every method that is not flagged
    failed has position_rmse_m (and heading_rmse_deg where it has attitude), present and finite
    (a missing metric is a failure, never a default);
  * every failed method carries a non-empty failure_reason, the run itself (simulation) did not
    fail, and the method failures are exactly those of EXPECTED_FAILURES with reasons
    matching its patterns (an unexpected failure, a reason of another kind, or an expected
    failure that no longer happens all fail the test),
  * in the moving-start scenarios no fused method diverged (MUST_NOT_DIVERGE),
  * WinTA-GIL's trigger rejected windows: counts of trigger accept=0 and reject events are
    printed, and scenarios listed in MUST_REJECT must have at least one.
Long scenarios get a CI override (SHORTEN); run with --full to use the files as written.

usage: stress_scenarios.py WINTA_BINARY STRESS_DIR [--full] [--only NAME] [--keep]
"""
import glob
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "support"))
from cli_test_support import cleanup, report  # noqa: E402

# CI overrides for scenarios that take minutes as written (documented in scenarios/stress/README.md).
SHORTEN = {"standstill": ["--set", "duration_s=60"],
           "long_outage": ["--set", "duration_s=90", "--set", "gnss.outages.0.duration_s=50"]}
# Methods that fail in a stress scenario, by design of the scenario, with a regex their
# failure_reason must match: {scenario: {method: pattern}}. Anything else flagged failed is a bug.
EXPECTED_FAILURES = {}
# Scenarios in which these methods must not diverge (metric "diverged", evaluation/divergence.h).
# Since the LIO estimates gravity and tests its assumed standstill against its first scans
# (estimator/docs/math.md, "LIO gravity and the start in motion"), that holds for every method in
# both moving starts (seq003 SUV at 1.5 m/s^2, street02 robot with a 0.48 m/s^2 step); before,
# the LIO started ~9 deg tilted on the SUV and every method fusing it diverged.
FUSED = {"gnss_ins", "baseline", "winta_gil", "winta_gil_consistent"}
LIO_FAMILY = {"lio_only", "baseline", "winta_gil", "winta_gil_consistent", "no_imu_comp", "no_quality_filter", "half_weight"}
MUST_NOT_DIVERGE = {"moving_start": FUSED | LIO_FAMILY, "moving_start_suv": FUSED | LIO_FAMILY}
# Known divergences, asserted so that the test fails the day they stop ({scenario: methods}).
KNOWN_DIVERGED = {}
# Methods without attitude: no heading_rmse_deg.
NO_ATTITUDE = {"gnss_only"}
# Scenarios whose bad windows WinTA-GIL must reject (trigger accept=0 or reject events).
MUST_REJECT = {"multipath_optimistic", "tunnel_degenerate", "standstill", "long_outage"}


def reject_nan(x):
    raise ValueError("NaN/Infinity literal %s in metrics.json" % x)


def main():
    args = sys.argv[1:]
    winta, sdir = os.path.abspath(args[0]), os.path.abspath(args[1])
    full = "--full" in args
    only = args[args.index("--only") + 1] if "--only" in args else None
    tmp = tempfile.mkdtemp(prefix="winta_stress_")
    fails = []
    files = sorted(glob.glob(os.path.join(sdir, "*.json")))
    if not files:
        print("no stress scenarios in", sdir)
        return 1
    try:
        for path in files:
            name = os.path.splitext(os.path.basename(path))[0]
            if only and name != only:
                continue
            out = os.path.join(tmp, name)
            cmd = [winta, "run", path, "--out", out] + ([] if full else SHORTEN.get(name, []))
            t0 = time.time()
            p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
            dt = time.time() - t0
            if p.returncode != 0:
                fails.append("%s: exit %d: %s" % (name, p.returncode, p.stderr.decode()[-400:]))
                continue
            try:
                with open(os.path.join(out, "metrics.json")) as f:
                    metrics = json.load(f, parse_constant=reject_nan)
            except ValueError as e:
                fails.append("%s: %s" % (name, e))
                continue
            methods = metrics.get("methods")
            if not isinstance(methods, dict) or not methods:
                fails.append("%s: metrics.json has no methods" % name)
                continue
            flags = {}
            for m, v in methods.items():
                if not isinstance(v, dict):
                    fails.append("%s: methods.%s is not an object" % (name, m))
                    continue
                if "failed" not in v:
                    fails.append("%s: %s has no failed flag" % (name, m))
                failed = bool(v.get("failed", 1))
                flags[m] = failed
                if failed:
                    reason = v.get("failure_reason")
                    expected = EXPECTED_FAILURES.get(name, {}).get(m)
                    if not isinstance(reason, str) or not reason.strip():
                        fails.append("%s: %s is flagged failed without a failure_reason" % (name, m))
                    elif expected is None:
                        fails.append("%s: %s failed unexpectedly: %s" % (name, m, reason))
                    elif not re.search(expected, reason):
                        fails.append("%s: %s failed for another reason than /%s/: %s" % (name, m, expected, reason))
                    continue
                for key in ("position_rmse_m", "heading_rmse_deg"):
                    if key == "heading_rmse_deg" and m in NO_ATTITUDE:
                        continue
                    if key not in v:
                        fails.append("%s: %s.%s is missing" % (name, m, key))
                        continue
                    x = v[key]
                    if not isinstance(x, (int, float)) or not math.isfinite(x):
                        fails.append("%s: %s.%s = %r but the method is not flagged failed" % (name, m, key, x))
            for m in sorted(MUST_NOT_DIVERGE.get(name, set())):
                if m not in methods:
                    fails.append("%s: %s missing (must not diverge)" % (name, m))
                elif methods[m].get("diverged") != 0:
                    fails.append("%s: %s diverged = %r (heading at %r s, position at %r s)"
                                 % (name, m, methods[m].get("diverged"), methods[m].get("heading_diverged_at_s"),
                                    methods[m].get("position_diverged_at_s")))
            for m in sorted(KNOWN_DIVERGED.get(name, set())):
                if methods.get(m, {}).get("diverged") != 1:
                    fails.append("%s: %s was known to diverge (KNOWN_DIVERGED) but diverged = %r: update the test"
                                 % (name, m, methods.get(m, {}).get("diverged")))
            for m in EXPECTED_FAILURES.get(name, {}):
                if not flags.get(m, False):
                    fails.append("%s: %s was expected to fail (EXPECTED_FAILURES) but did not: update the test" % (name, m))
            # the run's own status (the simulation; method failures are flagged per method above)
            if metrics.get("status") not in ("ok", "failed"):
                fails.append("%s: run status %r" % (name, metrics.get("status")))
            elif metrics.get("status") == "failed":
                fails.append("%s: the run failed: %s" % (name, metrics.get("reason") or "(no reason)"))
            accepts = rejects = trig_reject = 0
            reasons, solve_reasons = {}, {}
            with open(os.path.join(out, "events.jsonl")) as f:
                for line in f:
                    e = json.loads(line)
                    if e.get("method") != "winta_gil":
                        continue
                    kind, vals = e.get("kind"), e.get("values", {})
                    if kind == "trigger" and "accept" in vals:
                        if vals["accept"] == 0:
                            trig_reject += 1
                            why = e.get("note", "").split("reject")[-1].strip()
                            if not why:
                                fails.append("%s: WinTA-GIL trigger rejected a window at t=%s without a reason"
                                             % (name, e.get("t_s")))
                            reasons[why] = reasons.get(why, 0) + 1
                        else:
                            accepts += 1
                    elif kind == "reject":
                        rejects += 1
                        why = e.get("note", "").strip()
                        if not why:
                            fails.append("%s: WinTA-GIL reject event at t=%s without a reason" % (name, e.get("t_s")))
                        solve_reasons[why] = solve_reasons.get(why, 0) + 1
            failed_names = [m for m, f in flags.items() if f]
            print("%-22s %5.1f s  winta_gil windows: accepted %d, trigger-rejected %d %s, rejected after solve %d %s; "
                  "failed methods %s" % (name, dt, accepts, trig_reject, json.dumps(reasons, sort_keys=True), rejects,
                                         json.dumps(solve_reasons, sort_keys=True), failed_names or "none"))
            if name in MUST_REJECT and trig_reject + rejects == 0:
                fails.append("%s: WinTA-GIL rejected no window" % name)
            if name == "standstill" and accepts > 0:
                fails.append("standstill: WinTA-GIL accepted %d windows without motion" % accepts)
    finally:
        cleanup(tmp, "--keep" in args)
    return report(fails, "ok: all stress scenarios ran, no NaN, rejections counted")


if __name__ == "__main__":
    sys.exit(main())
