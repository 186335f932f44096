#!/usr/bin/env python3
"""Fit of the `imu.vibration` "car" preset to the real car log drive_0708, and the check of the
simulated IMU stream against the log (issue 18 part 3; results/realism/README.md, "Vibration").

usage:
  vibration_fit.py fit [--write-preset sim/imu/vibration_options.cpp]
      Welch PSDs of the real log in three conditions (stationary, 4-7 m/s, 8-12 m/s), least-squares
      fit of the closed-form model (sim/imu/vibration.h) to them; prints the parameters and the
      closed-form band table; --write-preset puts the parameters into the C++ preset.
  vibration_fit.py lines
      Gyro-y peak frequency and band RMS per speed bin: whether a line moves with the speed.
  vibration_fit.py compare STATIONARY_AND_FAST_EXPORT SLOW_EXPORT [--figure out.png]
      The same PSDs of `winta export` outputs (imu.txt + truth.nav) against the real log, per band,
      with the tolerance of the README; exit 1 if a band claimed by the model is outside it.

The log: /work/shared/data/real/rtklibexplorer-gnss-imu/drive_0708 (read-only; never copied).
Time base: the README's tag-envelope mapping, shifted by its cross-correlation estimate
(t_IMU = t_env - 0.105 s against the reported GNSS velocity), seconds from the first GNSS epoch.
Axes: sensor x, y, z are kept as body x, y, z (the repository's IMU->body rotation
(180, -6.79, 185.35) deg is a signed axis permutation up to 7 deg; PSDs do not see signs).
"""
import argparse
import math
import re
import sys

import numpy as np
from scipy import optimize, signal

LOG = "/work/shared/data/real/rtklibexplorer-gnss-imu/drive_0708"
G = 9.80665
FS = 100.0
NSEG = 256                       # Welch segment: 2.56 s, 0.39 Hz resolution, Hann, no overlap
BANDS = [(0.0, 5.0), (5.0, 20.0), (20.0, 35.0), (35.0, 50.0)]
CH = ["gyro x", "gyro y", "gyro z", "accel x", "accel y", "accel z"]
UNIT = ["deg/s"] * 3 + ["m/s^2"] * 3
STATIONARY_S = [(1.0, 36.5), (201.0, 208.0), (265.0, 266.5), (531.0, 548.0)]  # README |v| < 0.05, 1 s margins
CONDITIONS = {"stationary": None, "slow": (4.0, 7.0), "fast": (8.0, 12.0)}
TOL_DB = 3.0                     # per-band tolerance, justified in the README
ORDER = 2.0                      # engine harmonic order (firing frequency of a 4-cylinder)
RPM_PER_MPS, MAX_RPM = 0.0, 3000.0  # no line in the log tracks the speed (README): the harmonic stays at idle
GYRO_WHITE = 0.0038 ** 2         # log's IMU gyro noise 0.0038 deg/s/sqrt(Hz), one-sided [(deg/s)^2/Hz]
ACCEL_WHITE = (70e-6 * G) ** 2   # accel 70 ug/sqrt(Hz) [(m/s^2)^2/Hz]


# ---------------------------------------------------------------- closed form (= sim/imu/vibration.cpp)
def mode_psd(hz, zeta, f):
    """Two-sided PSD of the unit-variance resonance (vibration.h: road_mode_psd)."""
    w, W = 2 * math.pi * hz, 2 * math.pi * f
    return 4 * zeta * w * W ** 2 / ((w ** 2 - W ** 2) ** 2 + (2 * zeta * w * W) ** 2)


def aliased(hz, zeta, f, fs=FS, terms=200):
    """One-sided PSD of the point-sampled resonance: 2 sum_k S(f - k fs)."""
    k = np.arange(-terms, terms + 1)[:, None]
    return 2 * mode_psd(hz, zeta, f[None, :] - k * fs).sum(axis=0)


def alias_frequency(f, fs=FS):
    r = math.fmod(abs(f), fs)
    return fs - r if r > fs / 2 else r


_KERNEL_STEP = 0.01
_KERNELS = {}


def tone_kernel(f0, f):
    """Welch estimate (this script's settings) of a unit-RMS tone at f0 on the Welch bins f,
    averaged over the tone's phase; tabulated on a 0.01 Hz grid of f0."""
    key = int(round(f0 / _KERNEL_STEP))
    if key not in _KERNELS:
        n = np.arange(NSEG)
        x = np.sqrt(2) * np.sin(2 * math.pi * key * _KERNEL_STEP * n[None, :] / FS + np.linspace(0, math.pi, 8, endpoint=False)[:, None])
        _, p = signal.welch(x, fs=FS, nperseg=NSEG, noverlap=0, detrend=False, axis=1)
        _KERNELS[key] = p.mean(axis=0)
    return _KERNELS[key]


# ---------------------------------------------------------------- data
def read_real():
    d = np.loadtxt(f"{LOG}/imu_1934.csv", delimiter=",")
    t = 3.355 + 0.1404 - 0.105 + (d[:, 6] - 261916) / 1000 * 1.00001268
    x = np.c_[d[:, 3:6], d[:, 0:3] * G]
    rows = [l.split() for l in open(f"{LOG}/gnss_1934_sf.pos") if not l.startswith("%")]
    g = np.array([[float(v) for v in r[2:]] for r in rows])
    speed = np.interp(t, np.arange(len(g)) * 0.25, np.hypot(g[:, 13], g[:, 14]))
    stationary = np.zeros(len(t), bool)
    for a, b in STATIONARY_S:
        stationary |= (t >= a) & (t < b)
    return x, speed, stationary


def read_sim(directory):
    imu = np.loadtxt(f"{directory}/imu.txt")
    dt = np.diff(imu[:, 0], prepend=imu[0, 0] - 0.01)
    x = imu[:, 1:7] / dt[:, None]
    x[:, :3] = np.degrees(x[:, :3])
    nav = np.loadtxt(f"{directory}/truth.nav")
    speed = np.interp(imu[:, 0], nav[:, 1], np.linalg.norm(nav[:, 5:8], axis=1))
    return x, speed, speed < 0.05


def chunks(x, speed, mask_fn):
    """Periodograms of every non-overlapping NSEG chunk whose samples all satisfy the condition."""
    f, out, speeds = np.fft.rfftfreq(NSEG, 1.0 / FS), [], []
    for i in range(0, len(x) - NSEG + 1, NSEG):
        s = slice(i, i + NSEG)
        if mask_fn(s):
            f, p = signal.welch(x[s], fs=FS, nperseg=NSEG, noverlap=0, axis=0)
            out.append(p)
            speeds.append(speed[s].mean())
    return f, np.array(out), np.array(speeds)


def condition_psds(x, speed, stationary):
    res = {}
    for name, rng in CONDITIONS.items():
        if rng is None:
            fn = lambda s: stationary[s].all()
        else:
            fn = lambda s, rng=rng: ((speed[s] >= rng[0]) & (speed[s] <= rng[1])).all()
        f, p, v = chunks(x, speed, fn)
        res[name] = (f, p.mean(axis=0) if len(p) else None, v, len(p))
    return res


def band_power(f, p, lo, hi):
    k = (f >= lo) & ((f < hi) if hi < FS / 2 else (f <= hi))
    return np.trapz(p[k], f[k], axis=0) if k.sum() > 1 else p[k].sum(axis=0) * (f[1] - f[0])


# ---------------------------------------------------------------- model
# The engine harmonic is estimated directly (tone_estimate); the least squares fits the rest.
# Parameter vector: shared [log hz, squashed zeta] for the 2 engine-floor and the 3 road modes,
# the speed exponent, then per channel the log RMS of floor1, floor2, road1..3.
NMODES = 5


def tone_estimate(psds):
    """Frequency: the peak of the stationary gyro-y PSD in 20-45 Hz (taken as the true frequency,
    below Nyquist: it falls from 31.0 to 28.6 Hz from the log's start to its end as the idle drops
    while the engine warms; an alias from above Nyquist would move the other way or mean a
    3900 rpm idle). Per-channel RMS: power within +-2 Hz of the peak above the median level of
    the 3-6 Hz on either side."""
    f, p, _, _ = psds["stationary"]
    k = (f > 20) & (f < 45)
    f0 = float(f[k][np.argmax(p[k, 1])])
    near = np.abs(f - f0) <= 2.0
    side = (np.abs(f - f0) >= 3.0) & (np.abs(f - f0) <= 6.0)
    df = f[1] - f[0]
    rms = np.sqrt(np.maximum(0.0, (p[near] - np.median(p[side], axis=0)).sum(axis=0) * df))
    return 60.0 * f0 / ORDER, rms


def unpack(q):
    shared = [(math.exp(q[2 * i]), 0.01 + 0.94 / (1 + math.exp(-q[2 * i + 1]))) for i in range(NMODES)]
    i = 2 * NMODES
    return shared, q[i], np.exp(q[i + 1:].reshape(6, NMODES))


def tone_psd(idle, speeds, f):
    tone = np.zeros(len(f))
    for v in speeds:
        rpm = min(MAX_RPM, idle + RPM_PER_MPS * v)
        tone += tone_kernel(alias_frequency(ORDER * rpm / 60.0), f) / len(speeds)
    return tone


def model_psd(q, tone, f, speeds, ref=10.0):
    """Closed-form PSD of the model (+ the log's sensor white noise) for a set of chunk speeds;
    tone = (idle rpm, per-channel RMS)."""
    shared, p_exp, amps = unpack(q)
    white = np.array([GYRO_WHITE] * 3 + [ACCEL_WHITE] * 3)
    out = np.zeros((len(f), 6)) + white
    t = tone_psd(tone[0], speeds, f)
    g2 = np.mean([0.0 if v < 0.05 else (v / ref) ** (2 * p_exp) for v in speeds])
    shapes = [aliased(hz, z, f) for hz, z in shared]
    for c in range(6):
        out[:, c] += tone[1][c] ** 2 * t
        for m in range(NMODES):
            out[:, c] += (1.0 if m < 2 else g2) * amps[c, m] ** 2 * shapes[m]
    return out


def fit(psds):
    """Least squares in log band power over 2.3 Hz bands (6 Welch bins), so that a band keeps
    the power of a peak whatever its width."""
    f = psds["stationary"][0]
    tone = tone_estimate(psds)
    # moving: below 1 Hz is manoeuvres everywhere; heading rate and horizontal accelerations are
    # manoeuvres up to 5 Hz (the simulated truth brings its own there), so not fitted below 5 Hz
    lo_moving = np.array([1.0, 1.0, 5.0, 5.0, 5.0, 1.0])
    edges = np.arange(1, len(f), 6)
    def residual(q):
        r = []
        for name, (_, p, v, _) in psds.items():
            m = model_psd(q, tone, f, v)
            for c in range(6):
                lo = 0.3 if name == "stationary" else lo_moving[c]
                for a, b in zip(edges[:-1], edges[1:]):
                    if f[a] >= lo:
                        r.append(math.log10(m[a:b, c].sum()) - math.log10(p[a:b, c].sum()))
        return np.array(r)
    q0 = [math.log(40), 0.0, math.log(2.5), -1.0, math.log(1.8), -1.0, math.log(27.0), -1.5, math.log(80.0), 0.0, 0.5]
    q0 += [math.log(v) for c in range(6) for v in ([0.3, 0.1, 1.0, 3.0, 1.0] if c < 3 else [0.03, 0.02, 0.3, 0.3, 0.3])]
    sol = optimize.least_squares(residual, np.array(q0), method="trf", max_nfev=3000, x_scale="jac")
    return sol.x, tone, float(np.sqrt(np.mean(sol.fun ** 2)))


def band_table(psds, model_of):
    rows = []
    for name, (f, p, v, n) in psds.items():
        m = model_of(name, f, v)
        for c in range(6):
            for lo, hi in BANDS:
                pr, pm = band_power(f, p[:, c], lo, hi), band_power(f, m[:, c], lo, hi)
                rows.append((name, n, CH[c], lo, hi, math.sqrt(pr), math.sqrt(pm), 10 * math.log10(pm / pr)))
    return rows


def claimed(name, channel, lo):
    """Bands the model is meant to reproduce: all except 0-5 Hz while moving, which in the log
    holds the drive's own manoeuvres (turns up to 114 deg/s, braking, the parking-lot zigzags):
    a property of the route, produced by the simulated truth, not by the vibration model."""
    return not (name != "stationary" and lo == 0.0)


def print_table(rows, label):
    print(f"| condition (chunks) | channel | band [Hz] | real RMS | {label} RMS | {label} − real [dB] |")
    print("|---|---|---|---:|---:|---:|")
    for name, n, ch, lo, hi, pr, pm, db in rows:
        u = UNIT[CH.index(ch)]
        mark = "" if claimed(name, ch, lo) else " (not claimed)"
        print(f"| {name} ({n}) | {ch} | {lo:g}–{hi:g} | {pr:.3f} {u} | {pm:.3f} {u} | {db:+.1f}{mark} |")


def preset_lines(q, tone):
    shared, p_exp, amps = unpack(q)
    v3 = lambda a: "{" + ", ".join(f"{x:.4g}" for x in a) + "}"
    L = [f"  o.engine_idle_rpm = {tone[0]:.1f};", f"  o.engine_rpm_per_mps = {RPM_PER_MPS:g};",
         f"  o.engine_max_rpm = {MAX_RPM:g};", f"  o.engine_order = {ORDER:g};",
         f"  o.engine_gyro_rms_deg_s = Eigen::Vector3d{v3(tone[1][:3])};",
         f"  o.engine_accel_rms_mps2 = Eigen::Vector3d{v3(tone[1][3:])};",
         "  o.road_ref_speed_mps = 10.0;", f"  o.road_speed_exponent = {p_exp:.4g};"]
    for m in range(NMODES):
        name = f"engine_floor[{m}]" if m < 2 else f"road[{m - 2}]"
        L += [f"  o.{name}.hz = {shared[m][0]:.4g};", f"  o.{name}.damping = {shared[m][1]:.4g};",
              f"  o.{name}.gyro_rms_deg_s = Eigen::Vector3d{v3(amps[:3, m])};",
              f"  o.{name}.accel_rms_mps2 = Eigen::Vector3d{v3(amps[3:, m])};"]
    return L


def cmd_fit(args):
    psds = condition_psds(*read_real())
    q, tone, rms = fit(psds)
    print(f"fit: rms log10 residual {rms:.3f} ({10 * rms:.2f} dB per 2.3 Hz band)")
    for line in preset_lines(q, tone):
        print(line)
    print_table(band_table(psds, lambda name, f, v: model_psd(q, tone, f, v)), "closed form")
    if args.write_preset:
        text = open(args.write_preset).read()
        new = re.sub(r"(// FIT-BEGIN[^\n]*\n).*?(  // FIT-END)", lambda m: m.group(1) + "\n".join(preset_lines(q, tone)) + "\n" + m.group(2),
                     text, flags=re.S)
        open(args.write_preset, "w").write(new)


def cmd_lines(_args):
    """Where the gyro-y power sits against the speed: if the engine harmonic followed the road
    speed (rpm growing with v in gear) its line would move across the band from bin to bin."""
    x, speed, _ = read_real()
    per_chunk = []
    for i in range(0, len(x) - NSEG + 1, NSEG):
        s = slice(i, i + NSEG)
        f, p = signal.welch(x[s], fs=FS, nperseg=NSEG, noverlap=0, axis=0)
        per_chunk.append((speed[s].mean(), speed[s].std(), p[:, 1]))
    print("| speed [m/s] | chunks | gyro-y RMS > 5 Hz [deg/s] | peak 5-50 Hz [Hz] | RMS per 5 Hz band 0-50 Hz [deg/s] |")
    print("|---|---:|---:|---:|---|")
    for lo, hi in [(0, 0.05), (0.05, 4), (4, 6), (6, 8), (8, 10), (10, 12), (12, 14), (14, 17)]:
        ps = [p for v, sd, p in per_chunk if lo <= v < hi and sd < 1.0]  # steady speed within the chunk
        if not ps:
            continue
        p = np.mean(ps, axis=0)
        k = f > 5
        bands = " ".join(f"{math.sqrt(band_power(f, p, a, a + 5)):.2f}" for a in range(0, 50, 5))
        print(f"| {lo:g}–{hi:g} | {len(ps)} | {math.sqrt(band_power(f, p, 5, 50)):.2f} | {f[k][np.argmax(p[k])]:.1f} | {bands} |")
    return 0


def cmd_compare(args):
    real = condition_psds(*read_real())
    sim_a = condition_psds(*read_sim(args.fast))
    sim_b = condition_psds(*read_sim(args.slow))
    sim = {"stationary": sim_a["stationary"], "slow": sim_b["slow"], "fast": sim_a["fast"]}
    for k, v in sim.items():
        if v[3] == 0:
            sys.exit(f"compare: no simulated chunk in condition {k}")
    rows = band_table(real, lambda name, f, v: sim[name][1])
    print_table(rows, "sim")
    bad = [r for r in rows if claimed(r[0], r[2], r[3]) and abs(r[7]) > TOL_DB]
    worst = max(abs(r[7]) for r in rows if claimed(r[0], r[2], r[3]))
    print("\nRMS 5-50 Hz (the vibration proper), real / sim:")
    for name in CONDITIONS:
        f = real[name][0]
        print(f"  {name:10s} " + "  ".join(f"{CH[c]} {math.sqrt(band_power(f, real[name][1][:, c], 5, 50)):.3f} / "
                                         f"{math.sqrt(band_power(f, sim[name][1][:, c], 5, 50)):.3f}" for c in range(6)))
    print(f"\nclaimed bands: {sum(claimed(r[0], r[2], r[3]) for r in rows)}, outside ±{TOL_DB:g} dB: {len(bad)}, "
          f"worst |sim − real| {worst:.1f} dB")
    if args.figure:
        figure(real, sim, args.figure)
    if args.json:
        write_json(rows, args.json)
    return 1 if bad else 0


def write_json(rows, path):
    """Per band: real and simulated RMS, the power ratio sim / real (and in dB), pass or fail."""
    import json
    bands = []
    for name, n, ch, lo, hi, pr, pm, db in rows:
        c = claimed(name, ch, lo)
        bands.append({"condition": name, "chunks": n, "channel": ch, "unit": UNIT[CH.index(ch)], "band_hz": [lo, hi],
                      "real_rms": round(pr, 5), "sim_rms": round(pm, 5), "power_ratio": round((pm / pr) ** 2, 4),
                      "ratio_db": round(db, 2), "claimed": c, "pass": (abs(db) <= TOL_DB) if c else None})
    claimed_rows = [b for b in bands if b["claimed"]]
    out = {"tolerance_db": TOL_DB, "welch_segment_s": NSEG / FS, "conditions": {k: v for k, v in CONDITIONS.items()},
           "claimed_bands": len(claimed_rows), "passing": sum(b["pass"] for b in claimed_rows),
           "failing": [f"{b['condition']} {b['channel']} {b['band_hz'][0]:g}-{b['band_hz'][1]:g} Hz ({b['ratio_db']:+.1f} dB)"
                       for b in claimed_rows if not b["pass"]],
           "bands": bands}
    with open(path, "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")


def figure(real, sim, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(3, 6, figsize=(15, 7), sharex=True)
    for i, name in enumerate(CONDITIONS):
        for c in range(6):
            a = ax[i, c]
            a.semilogy(real[name][0], real[name][1][:, c], "k", lw=0.8, label="real drive_0708")
            a.semilogy(sim[name][0], sim[name][1][:, c], "C3", lw=0.8, label="sim (car preset)")
            if i == 0:
                a.set_title(CH[c], fontsize=9)
            if c == 0:
                a.set_ylabel(f"{name}\nPSD [unit²/Hz]", fontsize=8)
            a.tick_params(labelsize=7)
    for a in ax[-1]:
        a.set_xlabel("Hz", fontsize=8)
    ax[0, 0].legend(fontsize=7)
    fig.suptitle("IMU PSD, real car log vs `imu.vibration.preset = car` (Welch, 2.56 s Hann; gyro (deg/s)², accel (m/s²)²)",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=70)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    a = sub.add_parser("fit")
    a.add_argument("--write-preset")
    sub.add_parser("lines", help="gyro-y peak and band RMS per speed bin (is there a speed-tracking line?)")
    b = sub.add_parser("compare")
    b.add_argument("fast", help="winta export of the scenario (static start + cruise ~10 m/s)")
    b.add_argument("slow", help="winta export at cruise ~5.5 m/s")
    b.add_argument("--figure")
    b.add_argument("--json", help="per-band ratios and pass/fail")
    args = ap.parse_args()
    sys.exit({"fit": cmd_fit, "lines": cmd_lines, "compare": cmd_compare}[args.cmd](args))


if __name__ == "__main__":
    main()
