#!/usr/bin/python3
"""CLI tests of `winta sweep`, `winta report` and tools/slurm_mc.sh (issue 7).

Usage: sweep_report_test.py WINTA_BINARY   (cwd = source dir)
  1. a 2-point x 2-run sweep gives, per point, exactly the runs.jsonl of `winta mc --set key=value`
     (common random numbers: the same run seeds at every point);
  2. a bad point value exits 2 before anything is written; --resume recomputes nothing;
  2b. a swept key that monte_carlo.vary draws takes the sweep value and leaves the other draws as
     they were: the point equals `winta mc` with that key's draw pinned to the value
     ({"uniform": [v, v]} consumes the same random number), and the output says so; a string
     sweep (imu.preset) with a bad value exits 2 naming the key;
  3. Slurm array shards (SLURM_ARRAY_TASK_ID set by hand) + merge == one single-machine batch;
  4. `winta report` writes report.md, report.html and PNG + SVG figures for an mc dir (series) and a
     sweep dir (with the paired-difference heat maps and the verdict summary);
  5. tools/sensitivity_report.py on a sweep dir: its paired differences equal sweep.json's.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

WINTA = os.path.abspath(sys.argv[1])
SCEN = "tests/tools/cli/data/sweep_short.json"
KEY = "gnss.outages.0.duration_s"
failures = []


def run(args, env=None, expect=0):
    p = subprocess.run(args, capture_output=True, text=True, env=env)
    if p.returncode != expect:
        failures.append("%s: exit %d, expected %d\n%s%s" % (" ".join(args), p.returncode, expect, p.stdout, p.stderr))
    return p


def lines(path):
    with open(path) as f:
        return sorted(l for l in f.read().splitlines() if l.strip())


def check(cond, msg):
    if not cond:
        failures.append(msg)


tmp = tempfile.mkdtemp(prefix="winta_sweep_test_")
try:
    sw = tmp + "/sweep"
    run([WINTA, "sweep", SCEN, "--param", KEY + "=2,4", "--runs", "2", "--threads", "2", "--quiet", "--out", sw])
    for name in ("sweep.json", "sweep.md", "sweep_def.json", "points/0/runs.jsonl", "points/1/runs.jsonl",
                 "points/0/summary.json"):
        check(os.path.exists(sw + "/" + name), "sweep: missing " + name)
    sweep = json.load(open(sw + "/sweep.json"))
    check(sweep.get("kind") == "grid" and len(sweep.get("points", [])) == 2, "sweep.json: expected 2 grid points")
    check([p["params"][KEY] for p in sweep["points"]] == [2, 4], "sweep.json: point values %s" %
          [p["params"] for p in sweep["points"]])

    # 1. common random numbers: each point == mc with --set
    seeds = []
    for k, v in enumerate(("2", "4")):
        mc = "%s/mc_%s" % (tmp, v)
        run([WINTA, "mc", SCEN, "--runs", "2", "--set", KEY + "=" + v, "--quiet", "--out", mc])
        a, b = lines("%s/points/%d/runs.jsonl" % (sw, k)), lines(mc + "/runs.jsonl")
        check(len(a) == 2 and a == b, "point %d runs.jsonl differs from winta mc --set %s=%s:\n%s\n%s" % (k, KEY, v, a, b))
        seeds.append([json.loads(l)["seed"] for l in a])
    check(seeds[0] == seeds[1], "points use different run seeds: %s" % seeds)
    rec = [json.loads(l) for l in lines(sw + "/points/0/runs.jsonl")] + \
          [json.loads(l) for l in lines(sw + "/points/1/runs.jsonl")]
    check(rec[0]["methods"] != rec[2]["methods"], "points 0 and 1 gave identical metrics: the value was not applied")

    # 2. validation before anything runs; resume recomputes nothing
    bad = tmp + "/bad"
    p = run([WINTA, "sweep", SCEN, "--param", KEY + "=2,20", "--runs", "2", "--quiet", "--out", bad], expect=2)
    check("sweep point 1" in p.stderr and "/gnss/outages/0/duration_s" in p.stderr, "bad point message: " + p.stderr)
    check(not os.path.exists(bad), "bad sweep left an output directory behind")
    p = run([WINTA, "sweep", SCEN, "--param", "imu.preset=hg4930,nonesuch", "--runs", "1", "--quiet", "--out", bad],
            expect=2)
    check("/imu/preset" in p.stderr and not os.path.exists(bad), "bad string value message: " + p.stderr)

    # 2b. a key monte_carlo.vary draws: the sweep value replaces the draw, the other draws stay
    vs = tmp + "/vary_sweep"
    p = run([WINTA, "sweep", SCEN, "--param", "imu.noise_scale=1,2", "--runs", "2", "--quiet", "--out", vs])
    check("imu.noise_scale replaces its monte_carlo.vary draw" in p.stdout, "no replaced-draw note: " + p.stdout)
    vj = json.load(open(vs + "/sweep.json"))
    check(vj.get("replaced_draws") == ["imu.noise_scale"], "sweep.json replaced_draws: %s" % vj.get("replaced_draws"))
    pinned = '{"route.start_offset_m": {"uniform": [0.0, 40.0]}, "imu.noise_scale": {"uniform": [2, 2]}}'
    mc = tmp + "/mc_pinned"
    run([WINTA, "mc", SCEN, "--runs", "2", "--set", "monte_carlo.vary=" + pinned, "--quiet", "--out", mc])
    a, b = lines(vs + "/points/1/runs.jsonl"), lines(mc + "/runs.jsonl")
    check(len(a) == 2 and a == b, "vary-replaced point differs from mc with the draw pinned:\n%s\n%s" % (a, b))
    check(lines(vs + "/points/0/runs.jsonl") != a, "imu.noise_scale=1 and =2 gave identical runs")
    pv = vj["points"][1].get("paired", {}).get("winta_gil_vs_gnss_ins", {}).get("heading_rmse_deg", {})
    check(pv.get("n") == 2 and isinstance(pv.get("mean_diff"), float), "sweep.json paired differences: %s" % pv)
    run([WINTA, "sweep", SCEN, "--param", KEY + "=2,4", "--runs", "2", "--quiet", "--out", sw], expect=2)  # not fresh
    p = run([WINTA, "sweep", SCEN, "--param", KEY + "=2,4", "--runs", "2", "--quiet", "--out", sw, "--resume"])
    check(p.stderr.count("0 run now") == 2, "--resume reran runs: " + p.stderr)
    check(len(lines(sw + "/points/1/runs.jsonl")) == 2, "--resume duplicated runs")
    run([WINTA, "sweep", SCEN, "--param", KEY + "=2,3", "--runs", "2", "--quiet", "--out", sw, "--resume"], expect=2)

    # 3. Slurm job array by hand: shards + merge == single machine
    env = dict(os.environ, WINTA=WINTA)
    sl = tmp + "/slurm"
    for k in ("0", "1"):
        run(["bash", "tools/slurm_mc.sh", "shard", SCEN, "3", "2", sl], env=dict(env, SLURM_ARRAY_TASK_ID=k))
    run(["bash", "tools/slurm_mc.sh", "merge", SCEN, "3", "2", sl], env=env)
    single = tmp + "/single"
    run([WINTA, "mc", SCEN, "--runs", "3", "--threads", "2", "--quiet", "--out", single])
    check(lines(sl + "/merged/runs.jsonl") == lines(single + "/runs.jsonl") and len(lines(single + "/runs.jsonl")) == 3,
          "slurm shards + merge runs.jsonl differ from a single batch")
    sa, sb = json.load(open(sl + "/merged/summary.json")), json.load(open(single + "/summary.json"))
    check(sa == sb, "slurm merged summary.json differs from the single batch's")
    run(["bash", "tools/slurm_mc.sh", "shard", SCEN, "3", "2", sl], env=env, expect=1)  # no SLURM_ARRAY_TASK_ID

    # 4. report: mc dir with series, sweep dir
    mc = tmp + "/mc_2"
    run([WINTA, "report", mc])
    for f in ("report.md", "figures/heading_error_vs_time.png", "figures/heading_error_vs_time.svg",
              "figures/trajectory.png", "figures/dist_heading_rmse_deg.png"):
        check(os.path.exists(mc + "/" + f) and os.path.getsize(mc + "/" + f) > 1000, "report (mc): missing " + f)
    check("figures/heading_error_vs_time.png" in open(mc + "/report.md").read(), "report.md does not embed figures")
    run([WINTA, "report", sw])
    figs = os.listdir(sw + "/figures") if os.path.isdir(sw + "/figures") else []
    check(any(f.startswith("sweep_") and f.endswith(".png") for f in figs) and
          any(f.startswith("sweep_") and f.endswith(".svg") for f in figs), "report (sweep): no sweep figures: %s" % figs)
    # paired differences of the WinTA-GIL variant per point, and the one-figure verdict summary
    for f in ("paired_heatmap_heading_rmse_deg.png", "paired_verdicts.png"):
        check(f in figs, "report (sweep): missing %s: %s" % (f, figs))
    for d in (mc, sw):
        page = open(d + "/report.md").read() if os.path.exists(d + "/report.md") else ""
        check("skipped" not in page, "report %s: a step was skipped:\n%s" % (d, page[page.find("## Notes"):]))
        check(os.path.exists(d + "/report.html") and os.path.getsize(d + "/report.html") > 10000,
              "report %s: no report.html" % d)
    run([WINTA, "report", tmp + "/does_not_exist"], expect=2)

    # 5. the study report reads sweep dirs; its run-by-run differences equal the C++ ones
    study = tmp + "/study"
    shutil.copytree(vs, study + "/noise_scale")
    run(["/usr/bin/python3", "tools/sensitivity_report.py", study])
    for f in ("README.md", "noise_scale/sensitivity.md", "noise_scale/sensitivity.json",
              "noise_scale/paired_heading_rmse_deg.png"):
        check(os.path.exists(study + "/" + f), "sensitivity_report: missing " + f)
    if os.path.exists(study + "/noise_scale/sensitivity.json"):
        rows = json.load(open(study + "/noise_scale/sensitivity.json"))["rows"]
        cpp = json.load(open(vs + "/sweep.json"))["points"]
        got = 0
        for r in rows:
            c = cpp[r["point"]]["paired"].get("%s_vs_%s" % (r["a"], r["b"]), {}).get(r["metric"])
            if c and c.get("mean_diff") is not None:
                got += 1
                check(abs(r["mean_diff"] - c["mean_diff"]) < 1e-9 and r["n"] == c["n"],
                      "sensitivity_report vs sweep.json: %s" % ((r, c),))
        check(got > 0, "sensitivity_report: no paired rows to compare with sweep.json")
    run([WINTA, "report", mc, "--python", tmp + "/no_python"], expect=1)
finally:
    shutil.rmtree(tmp, ignore_errors=True)

if failures:
    print("\n".join("FAIL: " + f for f in failures))
    sys.exit(1)
print("sweep/report/slurm CLI tests: all passed")
