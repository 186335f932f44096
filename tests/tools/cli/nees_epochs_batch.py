#!/usr/bin/python3
"""Per-epoch NEES of a batch through everything a batch can do (issue 16 part 3, ctest cli_nees_epochs).

1. Reference: `winta mc --threads 2`. Its nees_epochs.json is recomputed here from the sidecar
   nees_epochs.jsonl alone: the per-epoch mean over the runs (float values, summed in run order:
   the same doubles), the chi2(M dof)/M bounds (their chi-square CDF must be 0.025 and 0.975), the
   fraction of epochs inside; the fused methods have one epoch per 0.1 s of the 12 s drive.
2. Shards 0/2 and 1/2 merged with `winta merge`: nees_epochs.json, summary.json and the sidecar
   (sorted) are the reference's bytes.
3. SIGKILLed at seeded random points and resumed until done: every run has exactly one sidecar
   line, the lines are the reference's, nees_epochs.json is the reference's bytes.
4. A batch begun by an older winta (no sidecar) and resumed: the per-epoch NEES covers the runs
   run since and says how many have none.

usage: nees_epochs_batch.py WINTA_BINARY SCENARIO [--runs N] [--kills K] [--keep]
"""
import json
import math
import os
import random
import shutil
import struct
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "support"))
from cli_test_support import cleanup, kill_and_resume, report  # noqa: E402


def sh(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if p.returncode != 0:
        raise RuntimeError("%s exited %d: %s" % (" ".join(cmd), p.returncode, p.stderr.decode()[:400]))
    return p.stdout.decode()


def lines(path):
    with open(path) as f:
        return [l for l in f.read().split("\n") if l.strip()]


def by_run(path):
    """Sidecar lines by run; a run with two lines is returned under key 'duplicates'."""
    out, dup = {}, []
    for l in lines(path):
        r = json.loads(l)["run"]
        if r in out:
            dup.append(r)
        out[r] = l
    return out, dup


def read(path):
    return open(path, "rb").read()


def chi2_cdf(x, k):
    """P(k/2, x/2) by its power series (k, x of a few tens here)."""
    a, y = 0.5 * k, 0.5 * x
    if y <= 0:
        return 0.0
    term = total = 1.0 / a
    n = 0
    while term > 1e-17 * total:
        n += 1
        term *= y / (a + n)
        total += term
    return math.exp(a * math.log(y) - y - math.lgamma(a)) * total


def as_float32(v):
    return struct.unpack("<f", struct.pack("<f", v))[0]


def recompute(sidecar_lines, records):
    """method -> quantity -> (epochs k, mean, runs) from the sidecar, runs in run order, failed methods out."""
    failed = {(r["run"], m) for r in records for m, v in r["methods"].items() if v.get("failed")}
    acc = {}
    for l in sorted(sidecar_lines, key=lambda l: json.loads(l)["run"]):
        j = json.loads(l)
        for m, qs in j["methods"].items():
            if (j["run"], m) in failed:
                continue
            for q, s in qs.items():
                ks = [k0 + i for k0, n in s["epochs"] for i in range(n)]
                a = acc.setdefault(m, {}).setdefault(q, {})
                for k, v in zip(ks, s["nees"]):
                    e = a.setdefault(k, [0.0, 0])
                    e[0] += as_float32(v)
                    e[1] += 1
    return {m: {q: sorted((k, e[0] / e[1], e[1]) for k, e in a.items() if e[1] >= 2) for q, a in qs.items()}
            for m, qs in acc.items()}


def check_against_sidecar(d, duration_s, fails):
    nj = json.load(open(os.path.join(d, "nees_epochs.json")))
    records = [json.loads(l) for l in lines(os.path.join(d, "runs.jsonl"))]
    want = recompute(lines(os.path.join(d, "nees_epochs.jsonl")), records)
    if set(want) != set(nj["methods"]):
        fails.append("nees_epochs.json methods %s, sidecar has %s" % (sorted(nj["methods"]), sorted(want)))
    for m, qs in want.items():
        for q, rows in qs.items():
            got = nj["methods"].get(m, {}).get(q)
            if not got:
                fails.append("%s.%s missing from nees_epochs.json" % (m, q))
                continue
            dof = 1 if q == "heading" else 3
            if [round(k * 0.1, 9) for k, _, _ in rows] != [round(t, 9) for t in got["t_s"]]:
                fails.append("%s.%s: epochs differ from the sidecar's" % (m, q))
                continue
            if [x for _, x, _ in rows] != got["mean"] or [n for _, _, n in rows] != got["runs"]:
                fails.append("%s.%s: per-epoch means are not the sidecar's mean over the runs" % (m, q))
            inside = 0
            for (_, x, n), lo, hi in zip(rows, got["lo"], got["hi"]):
                p_lo, p_hi = chi2_cdf(lo * n, n * dof), chi2_cdf(hi * n, n * dof)
                if abs(p_lo - 0.025) > 1e-7 or abs(p_hi - 0.975) > 1e-7:
                    fails.append("%s.%s: bounds [%g, %g] for M=%d have CDF %g, %g (want 0.025, 0.975)"
                                 % (m, q, lo, hi, n, p_lo, p_hi))
                    break
                inside += lo <= x <= hi
            if got["epochs"] != len(rows) or abs(got["fraction_inside"] - inside / len(rows)) > 1e-15:
                fails.append("%s.%s: fraction inside %r, recomputed %r" % (m, q, got["fraction_inside"], inside / len(rows)))
            if m != "gnss_only" and len(rows) != round(duration_s / 0.1) + 1:
                fails.append("%s.%s: %d epochs, want one per 0.1 s of the %g s drive" % (m, q, len(rows), duration_s))
    return nj


def main():
    args = sys.argv[1:]
    winta, scenario = os.path.abspath(args[0]), os.path.abspath(args[1])
    runs = int(args[args.index("--runs") + 1]) if "--runs" in args else 6
    kills = int(args[args.index("--kills") + 1]) if "--kills" in args else 3
    duration_s = json.load(open(scenario))["duration_s"]
    tmp = tempfile.mkdtemp(prefix="winta_nees_")
    fails = []
    rng = random.Random(16)  # fixed kill points
    base = [winta, "mc", scenario, "--runs", str(runs), "--quiet"]
    try:
        # 1. reference, checked against its own sidecar
        ref = os.path.join(tmp, "ref")
        t0 = time.time()
        sh(base + ["--threads", "2", "--out", ref])
        t_ref = time.time() - t0
        ref_lines, dup = by_run(os.path.join(ref, "nees_epochs.jsonl"))
        if sorted(ref_lines) != list(range(runs)) or dup:
            fails.append("reference sidecar holds runs %s (duplicates %s), want 0..%d once" % (sorted(ref_lines), dup, runs - 1))
        nj = check_against_sidecar(ref, duration_s, fails)
        summary = json.load(open(os.path.join(ref, "summary.json")))
        s_nees = summary.get("nees_epochs", {})
        for m, qs in nj["methods"].items():
            for q, v in qs.items():
                sv = s_nees.get("methods", {}).get(m, {}).get(q, {})
                if sv.get("fraction_inside") != v["fraction_inside"] or sv.get("epochs") != v["epochs"]:
                    fails.append("summary.json nees_epochs.%s.%s differs from nees_epochs.json" % (m, q))
        if "Per-epoch NEES" not in open(os.path.join(ref, "summary.md")).read():
            fails.append("summary.md has no per-epoch NEES section")

        # 2. shards merged
        s0, s1, merged = (os.path.join(tmp, n) for n in ("s0", "s1", "merged"))
        sh(base + ["--threads", "1", "--shard", "0/2", "--out", s0])
        sh(base + ["--threads", "1", "--shard", "1/2", "--out", s1])
        sh([winta, "merge", s0, s1, "--out", merged])
        for name in ("nees_epochs.json", "summary.json", "summary.md"):
            if read(os.path.join(merged, name)) != read(os.path.join(ref, name)):
                fails.append("%s of the merged shards differs from the 2-thread batch's" % name)
        m_lines = lines(os.path.join(merged, "nees_epochs.jsonl"))
        if m_lines != [ref_lines[r] for r in sorted(ref_lines)]:
            fails.append("merged sidecar is not the reference's lines sorted by run")

        # 3. kill + resume
        out = os.path.join(tmp, "killed")
        kill_points, attempts, rc, err = kill_and_resume(base + ["--threads", "2", "--out", out], kills, t_ref, rng)
        if rc != 0:
            fails.append("attempt %d exited %d: %s" % (attempts, rc, err[:300]))
        k_lines, dup = by_run(os.path.join(out, "nees_epochs.jsonl"))
        if dup or k_lines != ref_lines:
            fails.append("killed+resumed sidecar: runs %s, duplicates %s; lines equal the reference's: %s"
                         % (sorted(k_lines), dup, k_lines == ref_lines))
        if read(os.path.join(out, "nees_epochs.json")) != read(os.path.join(ref, "nees_epochs.json")):
            fails.append("killed+resumed nees_epochs.json differs from the reference's")
        print("kill points [s]: %s; %d invocations" % (", ".join("%.2f" % k for k in kill_points), attempts))

        # 4. a batch without a sidecar (older winta), two runs lost, resumed
        old = os.path.join(tmp, "old")
        shutil.copytree(ref, old)
        os.remove(os.path.join(old, "nees_epochs.jsonl"))
        keep = [l for l in lines(os.path.join(old, "runs.jsonl")) if json.loads(l)["run"] >= 2]
        open(os.path.join(old, "runs.jsonl"), "w").write("".join(l + "\n" for l in keep))
        sh(base + ["--threads", "1", "--out", old, "--resume"])
        o = json.load(open(os.path.join(old, "summary.json"))).get("nees_epochs", {})
        if o.get("runs") != 2 or o.get("runs_without_series") != runs - 2:
            fails.append("resumed old batch: nees_epochs runs %s, without series %s (want 2, %d)"
                         % (o.get("runs"), o.get("runs_without_series"), runs - 2))
        if sorted(by_run(os.path.join(old, "nees_epochs.jsonl"))[0].items()) != [(r, ref_lines[r]) for r in (0, 1)]:
            fails.append("resumed old batch: sidecar is not the reference's lines of runs 0 and 1")
        print("reference %.1f s; methods %s; fraction inside (heading, position): %s" % (
            t_ref, sorted(nj["methods"]),
            {m: (qs.get("heading", {}).get("fraction_inside"), qs.get("position", {}).get("fraction_inside"))
             for m, qs in nj["methods"].items()}))
    except RuntimeError as e:
        fails.append(str(e))
    finally:
        cleanup(tmp, "--keep" in args)
    return report(fails, "ok: per-epoch NEES recomputed from the sidecar; shards, kills and resumes give the same bytes")


if __name__ == "__main__":
    sys.exit(main())
