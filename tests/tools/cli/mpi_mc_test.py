#!/usr/bin/python3
"""`mpirun -np 2 winta mc` == a 1-process `winta mc` (build option WINTA_MPI, issue 7).

Usage: mpi_mc_test.py WINTA_BINARY MPIEXEC   (cwd = source dir)
Checks: runs.jsonl (sorted by run), summary.json and the per-epoch NEES (nees_epochs.jsonl sorted,
nees_epochs.json) of the 2-rank batch equal the single-process batch's; the per-rank record and
sidecar files partition the runs (rank r has the indices i % 2 == r);
--resume under mpirun recomputes nothing.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

WINTA, MPIEXEC = os.path.abspath(sys.argv[1]), sys.argv[2]
SCEN = "tests/tools/cli/data/sweep_short.json"
MPI = [MPIEXEC, "--allow-run-as-root", "--oversubscribe", "-np", "2"]
failures = []


def run(args, expect=0):
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode != expect:
        failures.append("%s: exit %d, expected %d\n%s%s" % (" ".join(args), p.returncode, expect, p.stdout, p.stderr))
    return p


def lines(path):
    if not os.path.exists(path):
        failures.append("missing " + path)
        return []
    with open(path) as f:
        return sorted(l for l in f.read().splitlines() if l.strip())


tmp = tempfile.mkdtemp(prefix="winta_mpi_test_")
try:
    m, s = tmp + "/mpi", tmp + "/single"
    p = run(MPI + [WINTA, "mc", SCEN, "--runs", "4", "--quiet", "--out", m])
    if "2 ranks gathered" not in p.stdout:
        failures.append("mpirun did not run 2 ranks (built without WINTA_MPI?):\n" + p.stdout + p.stderr)
    run([WINTA, "mc", SCEN, "--runs", "4", "--quiet", "--out", s])
    a, b = lines(m + "/runs.jsonl"), lines(s + "/runs.jsonl")
    if len(a) != 4 or a != b:
        failures.append("mpi runs.jsonl differs from the 1-process batch:\n%s\n%s" % (a, b))
    if os.path.exists(m + "/summary.json") and json.load(open(m + "/summary.json")) != json.load(open(s + "/summary.json")):
        failures.append("mpi summary.json differs from the 1-process batch's")
    if lines(m + "/nees_epochs.jsonl") != lines(s + "/nees_epochs.jsonl") or len(lines(m + "/nees_epochs.jsonl")) != 4:
        failures.append("mpi nees_epochs.jsonl (per-epoch NEES sidecar) differs from the 1-process batch's")
    if os.path.exists(m + "/nees_epochs.json") and open(m + "/nees_epochs.json", "rb").read() != open(s + "/nees_epochs.json", "rb").read():
        failures.append("mpi nees_epochs.json differs from the 1-process batch's")
    for r in (0, 1):
        idx = sorted(json.loads(l)["run"] for l in lines("%s/ranks/%d.jsonl" % (m, r)))
        if idx != [i for i in range(4) if i % 2 == r]:
            failures.append("rank %d ran %s" % (r, idx))
        idx = sorted(json.loads(l)["run"] for l in lines("%s/ranks/%d.nees_epochs.jsonl" % (m, r)))
        if idx != [i for i in range(4) if i % 2 == r]:
            failures.append("rank %d's nees sidecar holds %s" % (r, idx))
    p = run(MPI + [WINTA, "mc", SCEN, "--runs", "4", "--quiet", "--out", m, "--resume"])
    if "0 run now" not in p.stdout or lines(m + "/runs.jsonl") != b or lines(m + "/nees_epochs.jsonl") != lines(s + "/nees_epochs.jsonl"):
        failures.append("--resume under mpirun: " + p.stdout)
    run(MPI + [WINTA, "mc", SCEN, "--runs", "4", "--quiet", "--out", m], expect=2)  # not fresh: rank 0 refuses, all exit
finally:
    shutil.rmtree(tmp, ignore_errors=True)

if failures:
    print("\n".join("FAIL: " + f for f in failures))
    sys.exit(1)
print("mpi mc test: all passed")
