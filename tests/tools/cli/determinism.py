#!/usr/bin/python3
"""Determinism at CLI level (issue 9, ctest cli_determinism): the same seed gives identical bytes
  * runs.jsonl content and the per-epoch NEES sidecar nees_epochs.jsonl (sorted by run) for
    `winta mc --threads 1` vs `--threads 2`,
  * shards 0/2 + 1/2 merged with `winta merge` vs one batch (also summary.json/md, the per-epoch
    NEES nees_epochs.json and its sidecar nees_epochs.jsonl),
  * every output file of `winta run` run twice (only files that by design hold wall-clock
    figures may differ; they are listed in WALL_CLOCK and reported),
  * `winta run --batch-run 1` reproduces run 1 of the batch (seed, monte_carlo.vary draws, every
    method metric), so a batch run can be inspected with the full per-run outputs.

usage: determinism.py WINTA_BINARY SCENARIO [--runs N] [--keep]
"""
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "support"))
from cli_test_support import cleanup, report  # noqa: E402

# Files allowed to differ between two identical `winta run`s: none. If a file must carry
# timings, name it here with the reason.
WALL_CLOCK = set()


def sorted_lines(path):
    with open(path) as f:
        lines = [l for l in f.read().split("\n") if l.strip()]
    return sorted(lines, key=lambda l: json.loads(l)["run"])


def tree(root):
    out = {}
    for d, _, files in os.walk(root):
        for f in files:
            p = os.path.join(d, f)
            out[os.path.relpath(p, root)] = open(p, "rb").read()
    return out


def sh(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if p.returncode != 0:
        raise RuntimeError("%s exited %d: %s" % (" ".join(cmd), p.returncode, p.stderr.decode()[:400]))


def main():
    args = sys.argv[1:]
    winta, scenario = os.path.abspath(args[0]), os.path.abspath(args[1])
    runs = args[args.index("--runs") + 1] if "--runs" in args else "4"
    tmp = tempfile.mkdtemp(prefix="winta_det_")
    fails = []
    try:
        mc = [winta, "mc", scenario, "--runs", runs, "--quiet"]
        t1, t2 = os.path.join(tmp, "t1"), os.path.join(tmp, "t2")
        sh(mc + ["--threads", "1", "--out", t1])
        sh(mc + ["--threads", "2", "--out", t2])
        a, b = sorted_lines(os.path.join(t1, "runs.jsonl")), sorted_lines(os.path.join(t2, "runs.jsonl"))
        if len(a) != int(runs):
            fails.append("threads 1 batch holds %d runs, want %s" % (len(a), runs))
        if a != b:
            fails.append("runs.jsonl differs between --threads 1 and --threads 2")
        s0, s1, merged = (os.path.join(tmp, n) for n in ("s0", "s1", "merged"))
        sh(mc + ["--threads", "1", "--shard", "0/2", "--out", s0])
        sh(mc + ["--threads", "1", "--shard", "1/2", "--out", s1])
        sh([winta, "merge", s0, s1, "--out", merged])
        if sorted_lines(os.path.join(merged, "runs.jsonl")) != a:
            fails.append("shards 0/2 + 1/2 merged differ from one batch")
        for d in (t1, t2, merged):
            for name in ("nees_epochs.jsonl", "nees_epochs.json"):
                if not os.path.exists(os.path.join(d, name)):
                    raise RuntimeError("%s: no %s (per-epoch NEES)" % (d, name))
        if sorted_lines(os.path.join(t1, "nees_epochs.jsonl")) != sorted_lines(os.path.join(t2, "nees_epochs.jsonl")):
            fails.append("nees_epochs.jsonl differs between --threads 1 and --threads 2")
        if sorted_lines(os.path.join(merged, "nees_epochs.jsonl")) != sorted_lines(os.path.join(t2, "nees_epochs.jsonl")):
            fails.append("nees_epochs.jsonl of the merged shards differs from the 2-thread batch's")
        for name in ("summary.json", "summary.md", "nees_epochs.json"):
            pa, pb = os.path.join(t1, name), os.path.join(merged, name)
            if os.path.exists(pa) and os.path.exists(pb) and open(pa, "rb").read() != open(pb, "rb").read():
                fails.append("%s of the merged shards differs from the single batch's" % name)
            pc = os.path.join(t2, name)
            if os.path.exists(pa) and os.path.exists(pc) and open(pa, "rb").read() != open(pc, "rb").read():
                fails.append("%s differs between --threads 1 and --threads 2" % name)

        rb = os.path.join(tmp, "rb")
        sh([winta, "run", scenario, "--batch-run", "1", "--out", rb])
        rerun = json.load(open(os.path.join(rb, "metrics.json")))
        record = json.loads(next(l for l in a if json.loads(l)["run"] == 1))
        if rerun["seed"] != record["seed"] or rerun["methods"] != record["methods"]:
            fails.append("winta run --batch-run 1 differs from run 1 of the batch (seed %s vs %s)"
                         % (rerun["seed"], record["seed"]))

        r1, r2 = os.path.join(tmp, "r1"), os.path.join(tmp, "r2")
        sh([winta, "run", scenario, "--seed", "5", "--out", r1])
        sh([winta, "run", scenario, "--seed", "5", "--out", r2])
        f1, f2 = tree(r1), tree(r2)
        if sorted(f1) != sorted(f2):
            fails.append("winta run wrote different file sets: %s vs %s" % (sorted(f1), sorted(f2)))
        differ = sorted(k for k in f1 if k in f2 and f1[k] != f2[k])
        bad = [k for k in differ if k not in WALL_CLOCK]
        if bad:
            fails.append("winta run twice: files differ: %s" % bad)
        print("mc: %s runs identical across threads 1/2 and shards; winta run: %d files compared, differing: %s"
              % (runs, len(f1), differ or "none"))
    except RuntimeError as e:
        fails.append(str(e))
    finally:
        cleanup(tmp, "--keep" in args)
    return report(fails, "ok: deterministic")


if __name__ == "__main__":
    sys.exit(main())
