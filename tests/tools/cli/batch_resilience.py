#!/usr/bin/python3
"""Interrupted and failing batches at CLI level (issue 9, ctest cli_batch_resilience).

1. A reference batch runs uninterrupted.
2. The same batch is SIGKILLed at several random points (seeded, so the test is repeatable) and
   resumed with --resume until it finishes: runs.jsonl must hold every run exactly once and,
   sorted by run, equal the reference byte for byte.
3. A batch with a strict divergence threshold (evaluation.divergence_position_m) makes some runs
   fail deterministically; --rerun-failed must rerun exactly those and leave the others alone.
4. --out refuses an existing non-empty directory without --resume/--force (exit 2, untouched).

usage: batch_resilience.py WINTA_BINARY SCENARIO [--runs N] [--kills K] [--keep]
"""
import json
import os
import random
import re
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "support"))
from cli_test_support import cleanup, kill_and_resume, report  # noqa: E402


def records(path):
    """Parsed lines of runs.jsonl (all, in file order) and the raw lines."""
    with open(path) as f:
        lines = [l for l in f.read().split("\n") if l.strip()]
    return [json.loads(l) for l in lines], lines


def sorted_lines(path):
    recs, lines = records(path)
    return [l for _, l in sorted(zip([r["run"] for r in recs], lines))]


def main():
    args = sys.argv[1:]
    winta, scenario = os.path.abspath(args[0]), os.path.abspath(args[1])
    runs = int(args[args.index("--runs") + 1]) if "--runs" in args else 6
    kills = int(args[args.index("--kills") + 1]) if "--kills" in args else 4
    keep = "--keep" in args
    tmp = tempfile.mkdtemp(prefix="winta_batch_")
    fails = []
    rng = random.Random(9)  # fixed: the kill points are the same every time the test runs
    base = [winta, "mc", scenario, "--runs", str(runs), "--threads", "2", "--quiet"]
    try:
        # 1. reference
        ref = os.path.join(tmp, "ref")
        t0 = time.time()
        p = subprocess.run(base + ["--out", ref], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        t_ref = time.time() - t0
        if p.returncode != 0:
            print("reference batch failed:", p.stderr.decode())
            return 1
        ref_lines = sorted_lines(os.path.join(ref, "runs.jsonl"))
        assert len(ref_lines) == runs, len(ref_lines)
        print("reference: %d runs in %.1f s" % (runs, t_ref))

        # 2. kill + resume
        out = os.path.join(tmp, "killed")
        done_at_kill = []

        def count_recorded():
            rj = os.path.join(out, "runs.jsonl")
            done_at_kill.append(len(records(rj)[0]) if os.path.exists(rj) else 0)

        kill_points, attempts, rc, err = kill_and_resume(base + ["--out", out], kills, t_ref, rng, count_recorded)
        if rc != 0:
            fails.append("attempt %d exited %d: %s" % (attempts, rc, err.strip()[:300]))
        recs, _ = records(os.path.join(out, "runs.jsonl"))
        idx = [r["run"] for r in recs]
        if sorted(idx) != list(range(runs)):
            fails.append("killed batch: runs recorded %s, want each of 0..%d once" % (sorted(idx), runs - 1))
        if sorted_lines(os.path.join(out, "runs.jsonl")) != ref_lines:
            fails.append("killed+resumed runs.jsonl (sorted) differs from the uninterrupted batch")
        print("kill points [s]: %s; runs recorded at each kill: %s; %d invocations"
              % (", ".join("%.2f" % k for k in kill_points), done_at_kill, attempts))

        # 3. deterministic failures and --rerun-failed
        # The threshold splits the reference runs: between the smallest and the largest per-run
        # maximum position error (over all methods), so some runs fail and some do not whatever
        # the estimators' accuracy is (a fixed 0.3 m stopped failing any run once the LIO improved).
        ref_recs, _ = records(os.path.join(ref, "runs.jsonl"))
        run_max = sorted(max((m.get("max_position_error_m") or 0.0) for m in r["methods"].values()) for r in ref_recs)
        if run_max[0] >= run_max[-1]:
            fails.append("reference runs all have the same max position error %r: cannot split them" % run_max[0])
        threshold = 0.5 * (run_max[len(run_max) // 2 - 1] + run_max[len(run_max) // 2])
        print("strict divergence threshold %.4f m between per-run max errors %s" % (threshold, ["%.3f" % x for x in run_max]))
        strict = ["--set", "evaluation.divergence_position_m=%.6f" % threshold]
        fout = os.path.join(tmp, "failing")
        p = subprocess.run(base + strict + ["--out", fout], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        if p.returncode != 0:
            fails.append("failing batch exited %d: %s" % (p.returncode, p.stderr.decode()[:300]))
        else:
            recs1, lines1 = records(os.path.join(fout, "runs.jsonl"))
            failed = sorted(r["run"] for r in recs1 if r["status"] == "failed")
            ok = sorted(r["run"] for r in recs1 if r["status"] == "ok")
            print("strict divergence threshold: failed runs %s, ok runs %s" % (failed, ok))
            for r in recs1:
                if r["status"] == "failed" and not ("diverg" in r.get("reason", "") or "methods failed" in r.get("reason", "")):
                    fails.append("run %d failed without a divergence reason: %r" % (r["run"], r.get("reason")))
                if r["status"] == "failed" and "seed" not in r:
                    fails.append("failed run %d has no seed" % r["run"])
            if not failed or not ok:
                fails.append("need both failed and ok runs to test --rerun-failed (failed %s, ok %s)" % (failed, ok))
            p = subprocess.run(base + strict + ["--out", fout, "--rerun-failed"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
            msg = (p.stdout + p.stderr).decode()
            if p.returncode != 0:
                fails.append("--rerun-failed exited %d: %s" % (p.returncode, msg[:300]))
            m = re.search(r"(\d+) run now", msg)
            if not m or int(m.group(1)) != len(failed):
                fails.append("--rerun-failed ran %s runs, want exactly the %d failed ones (%s)"
                             % (m.group(1) if m else "?", len(failed), msg.strip()[:200]))
            recs2, lines2 = records(os.path.join(fout, "runs.jsonl"))
            if sorted(r["run"] for r in recs2) != list(range(runs)):
                fails.append("after --rerun-failed runs.jsonl holds %s" % sorted(r["run"] for r in recs2))
            # The ok runs are untouched (same lines, same order, first); the failed ones were
            # rerun with the same seed, so they fail again identically.
            ok_lines1 = [l for r, l in zip(recs1, lines1) if r["status"] == "ok"]
            if lines2[: len(ok_lines1)] != ok_lines1:
                fails.append("--rerun-failed touched runs that had not failed")
            if sorted(lines2) != sorted(lines1):
                fails.append("rerun of failed seeds is not reproducible (records differ)")

        # 4. --out safety
        before = open(os.path.join(ref, "runs.jsonl"), "rb").read()
        for label, cmd in [("mc", base + ["--out", ref]),
                           ("run", [winta, "run", scenario, "--out", ref])]:
            p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
            if p.returncode != 2:
                fails.append("%s into a non-empty --out exited %d (want 2)" % (label, p.returncode))
            if ref not in p.stderr.decode() and os.path.basename(ref) not in p.stderr.decode():
                fails.append("%s: refusal does not name the directory: %s" % (label, p.stderr.decode()[:200]))
        if open(os.path.join(ref, "runs.jsonl"), "rb").read() != before:
            fails.append("refused --out still modified runs.jsonl")
        other = os.path.join(tmp, "other")
        os.makedirs(other)
        open(os.path.join(other, "notes.txt"), "w").write("mine\n")
        p = subprocess.run(base + ["--out", other], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        if p.returncode != 2 or os.listdir(other) != ["notes.txt"]:
            fails.append("mc into a dir with a foreign file: exit %d, contents %s" % (p.returncode, os.listdir(other)))
    finally:
        cleanup(tmp, keep)
    return report(fails, "ok: kill/resume complete and identical, --rerun-failed exact, --out refuses non-empty dirs")


if __name__ == "__main__":
    sys.exit(main())
