#!/usr/bin/python3
"""Statistical regression tests of the paper suite (label `statistical`).

Each check runs one fixed-seed `winta mc` batch of a shortened paper scenario
(tests/statistical/scenarios/*.json) and tests it against the measured state of the method, with
bands derived from a large reference batch kept in tests/statistical/reference/<check>.json (its
command, master seed and run count are in the file; see tests/statistical/README.md). A band is
ref_mean +- K sqrt(1/n + 1/N_ref) ref_std for the mean of n paired differences (K = 4), so a check
fails if WinTA-GIL stops doing what it does AND if it suddenly does something else.

  winta_helps   60 deg heading prior on street02_short: startup heading RMSE of baseline minus
                winta_gil (and minus winta_gil_consistent) inside its band, in WinTA-GIL's favour
                with a paired Wilcoxon p < 0.01
  winta_equal   the 5 deg prior of the scenario: the same paired differences (startup and
                recovery) inside their bands (under these conditions the methods are ~equal)
  ablation      the paper's ablation claim as measured: for no_imu_comp, no_quality_filter and
                half_weight, (ablation - winta_gil) of the startup heading RMSE at the 60 deg
                prior inside its band; where the reference is significant, its sign too
  golden        the summary means of the first 8 runs of street02_short against
                tests/statistical/golden/street02_short_8runs.json (same seeds: bit-identical on
                one machine; the tolerance absorbs compiler/libm differences only)
  nees          mean heading NEES (dof 1) and position NEES (dof 3) inside the two-sided 99 %
                chi-square bounds for the mean of n_runs independent runs  [seq002_short]
  consistency   the same bounds on a short version of every paper analog (CONSISTENCY: building02,
                street02, seq002 from scenarios/, seq001 and seq003 cut to 60 s)

Usage: paper_stats.py --winta BIN --check NAME [--work DIR] [--set k=v]...
         [--regenerate-golden] [--make-reference --runs N --seed MASTER]
Exit 0 = pass, 1 = claim/test failed, 2 = usage/batch error. A batch error, a missing metric or a
script error is always a failure.
"""
import argparse
import fcntl
import hashlib
import json
import math
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SCEN = {"winta_helps": "street02_short", "winta_equal": "street02_short", "ablation": "street02_short",
        "golden": "street02_short", "nees": "seq002_short", "consistency": None}
# the consistency check: a short version of every paper analog, (scenario, --set list, runs). The
# street02 and seq002 batches are those of the golden and nees checks (shared under --reuse-batch);
# seq001 and seq003 are the paper scenarios cut to 60 s with the four filters only.
NEES_METHODS = ["gnss_ins", "baseline", "winta_gil", "winta_gil_consistent"]
PAPER_DIR = os.path.join(HERE, "..", "..", "scenarios", "paper")
FILTERS = ["estimator.methods=" + json.dumps(NEES_METHODS, separators=(",", ":"))]
CUT = ["duration_s=60"] + FILTERS
CONSISTENCY = [("building02_short", FILTERS, 8), ("street02_short", [], 8), ("seq002_short", [], None),
               (os.path.join(PAPER_DIR, "seq001.json"), CUT, 8), (os.path.join(PAPER_DIR, "seq003.json"), CUT, 8)]
# extra --set per check (on top of the scenario file) and the run count of the CI batch
LARGE_PRIOR = ["estimator.initial_heading_error_deg=60"]
CHECK_SETS = {"winta_helps": LARGE_PRIOR, "ablation": LARGE_PRIOR, "winta_equal": [], "golden": [], "nees": [],
              "consistency": []}
CHECK_RUNS = {"winta_helps": 16, "winta_equal": 16, "ablation": 16, "golden": 8, "nees": None,
              "consistency": None}
# what each check bands: (a, b, metric) is the paired difference a - b per run; (a, None, metric)
# is a's own value per run (what WinTA-GIL does: how often it injects, how good and how honest
# its windows are)
WINTA_DOES = [(m, None, k) for m in ["winta_gil", "winta_gil_consistent"]
              for k in ["winta_injections", "winta_window_yaw_error_rms_deg", "winta_sigma_calibration"]]
PAIRS = {
    "winta_helps": [("baseline", "winta_gil", "heading_rmse_deg"),
                    ("baseline", "winta_gil", "startup_heading_rmse_deg"),
                    ("baseline", "winta_gil_consistent", "heading_rmse_deg")] + WINTA_DOES,
    "winta_equal": [("baseline", "winta_gil", "startup_heading_rmse_deg"),
                    ("baseline", "winta_gil", "recovery_heading_rmse_deg"),
                    ("baseline", "winta_gil_consistent", "startup_heading_rmse_deg"),
                    ("baseline", "winta_gil_consistent", "recovery_heading_rmse_deg")] + WINTA_DOES,
    "ablation": [(m, "winta_gil", k) for m in ["no_imu_comp", "no_quality_filter", "half_weight"]
                 for k in ["heading_rmse_deg", "winta_window_yaw_error_rms_deg", "winta_sigma_calibration"]],
}
# the paired differences that must favour WinTA-GIL (mean > 0, Wilcoxon p < 0.01) in winta_helps
FAVOUR = {("baseline", "winta_gil", "heading_rmse_deg")}
BAND_K = 4.0
# floor of the reference std in a band: a count that happened to be constant over the reference
# (every run injected twice) still varies by one now and then
STD_FLOOR = {"winta_injections": 0.3}
REFERENCE_DIR = os.path.join(HERE, "reference")
# the golden batch is the first GOLDEN_RUNS runs of street02_short (WinTA-GIL triggers there)
GOLDEN_RUNS = 8
GOLDEN = os.path.join(HERE, "golden", "street02_short_8runs.json")
# golden tolerances: |x - ref| <= abs + rel * |ref| on the batch MEAN of each metric. Same seed and
# same code give identical bytes; these only absorb compiler/libm differences across machines.
GOLDEN_METRICS = ["startup_heading_rmse_deg", "heading_rmse_deg", "position_rmse_m", "recovery_heading_rmse_deg",
                  "heading_nees_mean", "position_nees_mean"]
GOLDEN_TOL = {"rel": 0.02, "abs": 1e-3}


def file_digest(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def run_batch(winta, scen, work, sets, runs=None, extra=(), reuse=False):
    """Runs one `winta mc` batch in work/<scen>-<digest of its arguments>/ and returns (summary, cmd,
    run_dir). Checks that ask for the same batch (winta_helps and ablation: same scenario, prior and
    runs) share the directory: with reuse, a batch already run there by the same command and the
    same binary (sha256 in batch_command.txt) is read instead of run again. A lock makes a second
    check started meanwhile (ctest -j) wait for the first one's batch."""
    path = scen if scen.endswith(".json") else os.path.join(HERE, "scenarios", scen + ".json")
    args = ["mc", path, "--threads", "2", "--force", "--quiet"]
    scen = os.path.splitext(os.path.basename(path))[0]
    if runs:
        args += ["--runs", str(runs)]
    args += list(extra)
    for s in sets:
        args += ["--set", s]
    out = os.path.join(work, scen + "-" + hashlib.sha256(" ".join(args).encode()).hexdigest()[:12])
    cmd = [winta] + args[:2] + ["--out", out] + args[2:]
    stamp = " ".join(cmd) + "\nbinary sha256 " + file_digest(winta)
    os.makedirs(work, exist_ok=True)
    with open(out + ".lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        done = os.path.join(out, "batch_command.txt")
        if reuse and os.path.exists(done) and open(done).read() == stamp:
            print("reusing", out, "(same command, same binary)", flush=True)
            return json.load(open(os.path.join(out, "summary.json"))), cmd, out
        print("+", " ".join(cmd), flush=True)
        r = subprocess.run(cmd)
        if r.returncode != 0:
            print("winta mc failed with", r.returncode)
            sys.exit(2)
        open(done, "w").write(stamp)
        return json.load(open(os.path.join(out, "summary.json"))), cmd, out


def stat(S, m, k):
    return S.get("methods", {}).get(m, {}).get(k)


def wilcoxon_p(d):
    """Two-sided Wilcoxon signed-rank test, normal approximation with tie correction (n >= 10)."""
    d = [x for x in d if x != 0.0]
    n = len(d)
    if n < 6:
        return None
    order = sorted(range(n), key=lambda i: abs(d[i]))
    ranks = [0.0] * n
    i = 0
    tie = 0.0
    while i < n:
        j = i
        while j + 1 < n and abs(d[order[j + 1]]) == abs(d[order[i]]):
            j += 1
        r = 0.5 * (i + j) + 1.0
        for q in range(i, j + 1):
            ranks[order[q]] = r
        t = j - i + 1
        tie += t ** 3 - t
        i = j + 1
    w = sum(r for r, x in zip(ranks, d) if x > 0)
    mu = n * (n + 1) / 4.0
    var = n * (n + 1) * (2 * n + 1) / 24.0 - tie / 48.0
    z = (w - mu) / math.sqrt(var) if var > 0 else 0.0
    return math.erfc(abs(z) / math.sqrt(2.0))


def paired_diffs(run_dir, a, b, k):
    """Per-run a - b of metric k (or a alone when b is None), in run order. A missing value is an
    error; a NaN (null: e.g. no injected window in that run) is left out."""
    d = []
    for line in open(os.path.join(run_dir, "runs.jsonl")):
        r = json.loads(line)
        ma, mb = r.get("methods", {}).get(a, {}), r.get("methods", {}).get(b, {}) if b else {}
        if k not in ma or (b and k not in mb):
            raise RuntimeError("run %s: %s.%s%s missing" % (r.get("run"), a, k, " or %s.%s" % (b, k) if b else ""))
        va, vb = ma[k], (mb[k] if b else 0.0)
        if isinstance(va, (int, float)) and isinstance(vb, (int, float)):
            d.append(va - vb)
    if len(d) < 2:
        raise RuntimeError("%s%s.%s: fewer than 2 finite values" % (a, "-" + b if b else "", k))
    return d


def pair_key(a, b, k):
    return "%s-%s.%s" % (a, b, k) if b else "%s.%s" % (a, k)


def mean_std(x):
    m = sum(x) / len(x)
    return m, math.sqrt(sum((v - m) ** 2 for v in x) / (len(x) - 1)) if len(x) > 1 else 0.0


def make_reference(check, run_dir, cmd):
    pairs = {}
    for a, b, k in PAIRS[check]:
        d = paired_diffs(run_dir, a, b, k)
        m, sd = mean_std(d)
        pairs[pair_key(a, b, k)] = {"mean": m, "std": sd, "n": len(d), "wilcoxon_p": wilcoxon_p(d),
                                         "identical": sum(1 for v in d if v == 0.0)}
    os.makedirs(REFERENCE_DIR, exist_ok=True)
    path = os.path.join(REFERENCE_DIR, check + ".json")
    json.dump({"check": check, "command": " ".join(cmd), "pairs": pairs}, open(path, "w"), indent=1, sort_keys=True)
    print("wrote", path)
    return True


def check_bands(check, run_dir, require_favour):
    ref = json.load(open(os.path.join(REFERENCE_DIR, check + ".json")))
    ok = True
    for a, b, k in PAIRS[check]:
        key = pair_key(a, b, k)
        r = ref["pairs"][key]
        d = paired_diffs(run_dir, a, b, k)
        m, _ = mean_std(d)
        half = BAND_K * math.sqrt(1.0 / len(d) + 1.0 / r["n"]) * max(r["std"], STD_FLOOR.get(k, 0.0))
        lo, hi = r["mean"] - half, r["mean"] + half
        p = wilcoxon_p(d)
        inside = lo <= m <= hi
        # the sign the reference established (its own 4-SE interval excludes 0) must hold too
        ref_se = r["std"] / math.sqrt(r["n"])
        sign_ok = True
        if b is not None and abs(r["mean"]) > BAND_K * ref_se:
            sign_ok = (m > 0) == (r["mean"] > 0)
        favour_ok = True
        if require_favour and (a, b, k) in FAVOUR:
            favour_ok = m > 0 and p is not None and p < 0.01
        passed = inside and sign_ok and favour_ok
        print("%s %s: mean diff %.4f (n %d, Wilcoxon p %s), band [%.4f, %.4f] from reference %.4f +- %.4f (n %d)%s"
              % ("PASS" if passed else "FAIL", key, m, len(d), "%.3g" % p if p is not None else "--", lo, hi,
                 r["mean"], r["std"], r["n"], "" if favour_ok else "; not in WinTA-GIL's favour at p < 0.01"))
        ok = ok and passed
    return ok


def check_golden(S, regenerate):
    cur = {m: {k: (stat(S, m, k) or {}).get("mean") for k in GOLDEN_METRICS} for m in S.get("methods", {})}
    if regenerate:
        json.dump({"scenario": "tests/statistical/scenarios/street02_short.json", "runs_requested": GOLDEN_RUNS, "runs": S["runs"],
                   "tolerance": GOLDEN_TOL,
                   "regenerate": "/usr/bin/python3 tests/statistical/paper_stats.py --winta build/bin/winta --check golden --regenerate-golden",
                   "means": cur}, open(GOLDEN, "w"), indent=1, sort_keys=True)
        print("wrote", GOLDEN)
        return True
    ref = json.load(open(GOLDEN))
    tol = ref["tolerance"]
    ok = ref["runs"]["ok"] == S["runs"]["ok"]
    if not ok:
        print("FAIL ok runs %s vs golden %s" % (S["runs"]["ok"], ref["runs"]["ok"]))
    for m, km in ref["means"].items():
        for k, r in km.items():
            c = cur.get(m, {}).get(k)
            if r is None and c is None:
                continue
            if r is None or c is None or abs(c - r) > tol["abs"] + tol["rel"] * abs(r):
                print("FAIL %s.%s = %s, golden %s" % (m, k, c, r))
                ok = False
    print("golden:", "PASS" if ok else "FAIL")
    return ok


def chi2_quantile(p, k):
    # Wilson-Hilferty (relative error ~1e-3 for k >= 3; k here is n_runs * dof >= 16)
    z = math.sqrt(2.0) * erfinv(2.0 * p - 1.0)
    return k * (1.0 - 2.0 / (9.0 * k) + z * math.sqrt(2.0 / (9.0 * k))) ** 3


def erfinv(y):
    # bisection on math.erf: slow but exact enough
    lo, hi = -6.0, 6.0
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        if math.erf(mid) < y:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def check_nees(S, label=""):
    # A run's time-mean NEES is treated as one chi-square(dof) draw per run (conservative: the time
    # average has a smaller spread than one draw, so these bounds are wide, never too tight; an error
    # that is constant over the run, e.g. an unobservable misalignment, makes it exactly one draw).
    ok = True
    for m in NEES_METHODS:
        for k, dof in [("heading_nees_mean", 1), ("position_nees_mean", 3)]:
            s = stat(S, m, k)
            if not s:
                print("FAIL %s.%s missing" % (m, k))
                ok = False
                continue
            n = s["n"]
            lo, hi = chi2_quantile(0.005, n * dof) / n, chi2_quantile(0.995, n * dof) / n
            inside = lo <= s["mean"] <= hi
            print("%s %s%s.%s: mean %.3f, 99 %% bounds [%.3f, %.3f] (dof %d, n %d)"
                  % ("PASS" if inside else "FAIL", label, m, k, s["mean"], lo, hi, dof, n))
            ok = ok and inside
    return ok


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--winta", required=True)
    ap.add_argument("--check", required=True, choices=sorted(SCEN))
    ap.add_argument("--work", default=None)
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--regenerate-golden", action="store_true")
    ap.add_argument("--make-reference", action="store_true", help="write tests/statistical/reference/<check>.json")
    ap.add_argument("--runs", type=int, default=None, help="with --make-reference: the reference batch size")
    ap.add_argument("--seed", type=int, default=None, help="with --make-reference: its master seed")
    ap.add_argument("--reuse-batch", action="store_true", help="reuse the batch in --work if it was run by the same command and binary (another check's)")
    a = ap.parse_args()
    work = a.work or tempfile.mkdtemp(prefix="winta_stat_")
    scen = SCEN[a.check]
    sets = CHECK_SETS[a.check] + a.set
    runs = a.runs if a.make_reference else CHECK_RUNS[a.check]
    extra = ["--seed", str(a.seed)] if a.make_reference and a.seed is not None else []
    if a.check == "consistency":
        ok = True
        for scen_c, sets_c, runs_c in CONSISTENCY:
            S, _, _ = run_batch(a.winta, scen_c, work, sets_c + a.set, runs_c, extra, a.reuse_batch)
            ok = check_nees(S, os.path.splitext(os.path.basename(scen_c))[0] + " ") and ok
        print("RESULT", a.check, "PASS" if ok else "FAIL")
        sys.exit(0 if ok else 1)
    S, cmd, run_dir = run_batch(a.winta, scen, work, sets, runs, extra, a.reuse_batch)
    if a.make_reference:
        if a.check not in PAIRS:
            print("--make-reference applies to", sorted(PAIRS))
            sys.exit(2)
        ok = make_reference(a.check, run_dir, cmd)
    elif a.check == "winta_helps":
        ok = check_bands(a.check, run_dir, require_favour=True)
    elif a.check in ("winta_equal", "ablation"):
        ok = check_bands(a.check, run_dir, require_favour=False)
    elif a.check == "golden":
        ok = check_golden(S, a.regenerate_golden)
    else:
        ok = check_nees(S)
    print("RESULT", a.check, "PASS" if ok else "FAIL")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
