#!/usr/bin/python3
"""winta replay at CLI level (issue 6, ctest cli_replay):
  1. bad description keys / values / files -> exit 2, the error names the key, no --out dir;
  2. a replay of `winta export` output (KF-GINS imu.txt + gnss.txt + truth.nav + lidar/*.pcd of a
     simulated run) reproduces that run's gnss_ins trajectory, and winta's LIO run on the exported
     PCD scans (source.pcd_dir) reproduces the run's lio_only and baseline (end to end).

usage: replay_cli_test.py WINTA_BINARY [--keep]
"""
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

WINTA = sys.argv[1]
KEEP = "--keep" in sys.argv
CAR = "scenarios/replay/rtklibexplorer_car.json"
SCEN = "scenarios/default.json"
SEED = "3"
# Replay vs run of the same streams: the KF-GINS text files round the increments (%.12g-class)
# and the first IMU dt is taken from the second, so the two filters differ by rounding only.
TOL_POS_M = 0.05
TOL_YAW_DEG = 0.1

failures = []


def run(args, expect=None):
    p = subprocess.run([WINTA] + args, capture_output=True, text=True)
    if expect is not None and p.returncode != expect:
        failures.append(f"{' '.join(args)}: exit {p.returncode}, expected {expect}\n{p.stdout}\n{p.stderr}")
    return p


def read_tum(path):
    out = {}
    with open(path) as f:
        for line in f:
            if not line.strip() or line.startswith("#"):
                continue
            v = [float(x) for x in line.split()]
            out[round(v[0], 6)] = v
    return out


def yaw(qx, qy, qz, qw):
    return math.atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz))


tmp = tempfile.mkdtemp(prefix="winta_replay_cli_")
try:
    # 1. Bad input: exit 2, names the key, leaves no output directory.
    bad = [
        (["--set", "source.bogus=1"], "/source/bogus"),
        (["--set", "estimator.ekf.gyro_arw_deg_sqrt_h=-3"], "/estimator/ekf/gyro_arw_deg_sqrt_h"),
        (["--set", "gnss.outages.0.start_s=\"soon\""], "/gnss/outages/0/start_s"),
        (["--set", "initial_heading.source=\"compass\""], "/initial_heading/source"),
        (["--set", "real_log.time_mapping=\"pps\""], "/real_log/time_mapping"),
    ]
    # With the real log absent, the loader stops at the first missing data file of the
    # description, so a missing-file check is only meaningful where the data exists.
    real_dir = os.path.join(os.path.dirname(os.path.abspath(CAR)), "..", "..", "..", "shared", "data", "real")
    if os.path.isdir(real_dir):
        bad.append((["--set", "source.imu=\"no_such_file.csv\""], "no_such_file.csv"))
    else:
        print(f"note: {real_dir} absent: missing-file check on the real-log description skipped")
    for k, (sets, needle) in enumerate(bad):
        out = os.path.join(tmp, f"bad{k}")
        p = run(["replay", CAR] + sets + ["--out", out], expect=2)
        if needle not in p.stderr:
            failures.append(f"bad input {sets}: stderr does not name {needle}: {p.stderr}")
        if os.path.exists(out):
            failures.append(f"bad input {sets}: created {out}")
    unknown_top = os.path.join(tmp, "unknown.json")
    with open(unknown_top, "w") as f:
        json.dump({"extends": os.path.abspath(CAR), "sorce": {}}, f)
    p = run(["replay", unknown_top, "--out", os.path.join(tmp, "bad_top")], expect=2)
    if "/sorce" not in p.stderr:
        failures.append(f"unknown top-level key not named: {p.stderr}")

    # 2. Export -> replay reproduces the simulated run's gnss_ins.
    exp, rdir, pdir = (os.path.join(tmp, n) for n in ("export", "run", "replay"))
    # The KF-GINS GNSS format carries no fix status, and the EKF's GNSS-error states restart on
    # every status change (estimator/docs/math.md): with them on, the run (FIX/FLOAT/SINGLE from the
    # simulator) and the replay (one status) would differ by design, not by a reader error.
    sets = ["--set", "estimator.initial_heading_error_deg=0", "--set", "estimator.ekf.estimate_gnss_error=false"]
    methods = ["gnss_ins", "lio_only", "baseline"]
    run(["export", SCEN, "--seed", SEED, "--out", exp] + sets, expect=0)
    run(["run", SCEN, "--seed", SEED, "--out", rdir] + sets + ["--set", "estimator.methods=" + json.dumps(methods)],
        expect=0)
    with open(os.path.join(exp, "scenario.resolved.json")) as f:
        scen = json.load(f)
    veh = scen["vehicle"]
    if any(abs(a) > 1e-12 for a in veh["rpy_v_imu_deg"]):
        failures.append("test assumes rpy_v_imu_deg = 0 to derive the lever arm")
    lever = [a - b for a, b in zip(veh["p_v_antenna_m"], veh["p_v_imu_m"])]
    lever_lidar = [a - b for a, b in zip(veh["p_v_lidar_m"], veh["p_v_imu_m"])]
    est = dict(scen["estimator"])
    est["methods"] = methods
    est.pop("initial_heading_error_deg", None)
    desc = {
        "name": "export_replay",
        "source": {"format": "kfgins", "imu": "export/imu.txt", "gnss": "export/gnss.txt",
                   "truth_nav": "export/truth.nav", "file_time_of_t0_s": 100000.0, "gps_week": 2300,
                   "pcd_dir": "export/lidar"},
        "origin_lat_deg": scen["origin"]["lat_deg"], "origin_lon_deg": scen["origin"]["lon_deg"],
        "origin_h_m": scen["origin"]["h_m"],
        "mounting": {"p_b_antenna_m": lever, "p_b_lidar_m": lever_lidar, "rpy_lidar_deg": veh["rpy_v_lidar_deg"]},
        "initial_heading": {"source": "truth", "sigma_deg": 0.0},
        "estimator": est,
    }
    dpath = os.path.join(tmp, "export_replay.json")
    with open(dpath, "w") as f:
        json.dump(desc, f, indent=1)
    p = run(["replay", dpath, "--out", pdir], expect=0)
    print(p.stdout)
    if p.returncode == 0:
        for meth in methods:
            a = read_tum(os.path.join(rdir, meth + ".tum"))
            b = read_tum(os.path.join(pdir, meth + ".tum"))
            common = sorted(set(a) & set(b))
            if len(common) < 0.9 * max(len(a), 1):
                failures.append(f"{meth}: only {len(common)} of {len(a)} run samples have a replay sample at the same time")
            dp = max((math.dist(a[t][1:4], b[t][1:4]) for t in common), default=float("inf"))
            dy = max((abs(math.degrees(math.remainder(yaw(*a[t][4:8]) - yaw(*b[t][4:8]), 2 * math.pi))) for t in common),
                     default=float("inf"))
            print(f"export replay vs run {meth}: {len(common)} common samples, max |dp| = {dp:.4g} m, "
                  f"max |dyaw| = {dy:.4g} deg")
            if dp > TOL_POS_M:
                failures.append(f"replay {meth} differs from the run by {dp} m (tolerance {TOL_POS_M})")
            if dy > TOL_YAW_DEG:
                failures.append(f"replay {meth} yaw differs from the run by {dy} deg (tolerance {TOL_YAW_DEG})")
        with open(os.path.join(pdir, "metrics.json")) as f:
            m = json.load(f)
        if m["methods"]["baseline"]["applicable"] != 1:
            failures.append("baseline with the PCD LIO source must be applicable")
        if m["run"]["lio_samples"] < 10:
            failures.append(f"LIO on the exported PCD scans gave only {m['run']['lio_samples']} outputs")
        if not os.path.exists(os.path.join(pdir, "lio.tum")):
            failures.append("missing output lio.tum (LIO trajectory of the PCD source)")
        for fname in ("metrics.json", "events.jsonl", "replay.resolved.json", "gnss.jsonl"):
            if not os.path.exists(os.path.join(pdir, fname)):
                failures.append(f"missing output {fname}")

    # 3. Closed-form check in place of KF-GINS (not installable here): a static, level, north-
    #    facing IMU with the exact specific force and Earth rate of the site (same WGS84 normal
    #    gravity as core/geodesy), no noise, GNSS fixed at the site with a 30 s outage and no ZUPT.
    #    The answer is zero drift; the replay must stay within millimetres.
    lat, lon, h = 30.5, 114.3, 20.0
    phi = math.radians(lat)
    s2 = math.sin(phi) ** 2
    a_wgs, f_wgs = 6378137.0, 1.0 / 298.257223563
    e2 = f_wgs * (2.0 - f_wgs)
    g0 = 9.7803253359 * (1.0 + 0.00193185265241 * s2) / math.sqrt(1.0 - e2 * s2)
    g = g0 * (1.0 - 2.0 / a_wgs * (1.0 + f_wgs + 0.00344978650684 - 2.0 * f_wgs * s2) * h + 3.0 / a_wgs ** 2 * h * h)
    w_ie = 7.2921151467e-5
    dt, t0, dur = 0.01, 1000.0, 90.0
    sdir = os.path.join(tmp, "static")
    os.makedirs(sdir)
    with open(os.path.join(sdir, "imu.txt"), "w") as f:
        for k in range(1, int(round(dur / dt)) + 1):
            f.write(f"{t0 + k * dt:.6f} {w_ie * math.cos(phi) * dt:.17g} 0 {-w_ie * math.sin(phi) * dt:.17g} "
                    f"0 0 {-g * dt:.17g}\n")
    with open(os.path.join(sdir, "gnss.txt"), "w") as f:
        for k in range(0, int(dur) + 1):
            f.write(f"{t0 + k:.3f} {lat:.10f} {lon:.10f} {h:.4f} 0.01 0.01 0.02\n")
    sdesc = {
        "name": "static_closed_form",
        "source": {"format": "kfgins", "imu": "static/imu.txt", "gnss": "static/gnss.txt", "file_time_of_t0_s": t0},
        "origin_lat_deg": lat, "origin_lon_deg": lon, "origin_h_m": h,
        "initial_heading": {"source": "prior", "yaw_deg": 0.0, "sigma_deg": 1.0},
        "gnss": {"outages": [{"start_s": 40.0, "duration_s": 30.0}]},
        "estimator": {"methods": ["gnss_ins"], "zupt_static_start": False},
    }
    spath = os.path.join(tmp, "static.json")
    with open(spath, "w") as f:
        json.dump(sdesc, f, indent=1)
    p = run(["replay", spath, "--out", os.path.join(tmp, "static_out")], expect=0)
    if p.returncode == 0:
        with open(os.path.join(tmp, "static_out", "metrics.json")) as f:
            gi = json.load(f)["methods"]["gnss_ins"]
        print(f"static closed form: 30 s outage drift max {gi['outage_max_drift_m']:.3g} m over "
              f"{gi['outage_reference_epochs']} epochs (closed form 0)")
        if not (gi["outage_reference_epochs"] >= 29 and gi["outage_max_drift_m"] < 0.005):
            failures.append(f"static closed-form replay drifts {gi['outage_max_drift_m']} m in 30 s (expected < 5 mm)")
finally:
    if KEEP:
        print("kept", tmp)
    else:
        shutil.rmtree(tmp, ignore_errors=True)

for f in failures:
    print("FAIL:", f)
print("cli_replay:", "FAILED" if failures else "ok")
sys.exit(1 if failures else 0)
