#!/usr/bin/python3
"""Mutated log files through `winta replay` (issue 9, ctest cli_replay_bad_logs).

`winta export` writes one short run's KF-GINS streams (imu.txt, gnss.txt, truth.nav); each is
then broken in one place (truncated line, non-numeric field, NaN, duplicated timestamp,
non-monotonic timestamp) and replayed. Each replay must exit 2, name the file and the line
("imu.txt:10") on stderr, and leave no --out directory. The reader-level versions of these
mutations (every reader, exact InputError line) are in tests/tools/io/*_test.cpp (H7).
Exits 77 (ctest SKIP) when the binary has no `replay` command.

usage: replay_bad_logs.py WINTA_BINARY SCENARIO [--keep]
"""
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "support"))
from cli_test_support import cleanup, report  # noqa: E402

# file -> (column index of the time tag, 1-based line to break)
FILES = {"imu.txt": (0, 10), "gnss.txt": (0, 5), "truth.nav": (1, 10)}


def mutations(lines, tcol, k):
    """Yields (name, new_lines); the error must be reported at line k (1-based)."""
    i = k - 1

    def with_line(text):
        out = list(lines)
        out[i] = text
        return out

    f = lines[i].split()
    yield "truncated", with_line(" ".join(f[: max(1, len(f) - 2)]))
    g = list(f); g[tcol + 1] = "abc"; yield "non_numeric", with_line(" ".join(g))
    g = list(f); g[tcol + 1] = "nan"; yield "nan", with_line(" ".join(g))
    g = list(f); g[tcol] = lines[i - 1].split()[tcol]; yield "duplicated_time", with_line(" ".join(g))
    g = list(f); g[tcol] = lines[i - 2].split()[tcol]; yield "non_monotonic_time", with_line(" ".join(g))


def main():
    winta, scenario = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    helptext = subprocess.run([winta, "--help"], capture_output=True, text=True).stdout
    if "replay" not in helptext:
        print("SKIP: this winta has no replay command")
        return 77
    tmp = tempfile.mkdtemp(prefix="winta_badlogs_")
    fails, n = [], 0
    try:
        exp = os.path.join(tmp, "export")
        p = subprocess.run([winta, "export", scenario, "--seed", "3", "--no-lidar", "--out", exp], capture_output=True, text=True)
        if p.returncode != 0:
            print("export failed:", p.stderr)
            return 1
        with open(os.path.join(exp, "scenario.resolved.json")) as f:
            scen = json.load(f)
        veh = scen["vehicle"]
        lever = [a - b for a, b in zip(veh["p_v_antenna_m"], veh["p_v_imu_m"])]
        originals = {}
        for name in FILES:
            with open(os.path.join(exp, name)) as f:
                originals[name] = f.read().splitlines()

        def description(files_dir):
            return {
                "name": "bad_logs",
                "source": {"format": "kfgins", "imu": os.path.join(files_dir, "imu.txt"),
                           "gnss": os.path.join(files_dir, "gnss.txt"),
                           "truth_nav": os.path.join(files_dir, "truth.nav"),
                           "file_time_of_t0_s": 100000.0, "gps_week": 2300},
                "origin_lat_deg": scen["origin"]["lat_deg"], "origin_lon_deg": scen["origin"]["lon_deg"],
                "origin_h_m": scen["origin"]["h_m"],
                "mounting": {"p_b_antenna_m": lever},
                "initial_heading": {"source": "truth", "sigma_deg": 0.0},
                "estimator": {"methods": ["gnss_ins"]},
            }

        # The unmutated logs must replay (else every check below would pass for the wrong reason).
        good = os.path.join(tmp, "good.json")
        with open(good, "w") as f:
            json.dump(description(exp), f)
        p = subprocess.run([winta, "replay", good, "--out", os.path.join(tmp, "good_out")], capture_output=True, text=True)
        if p.returncode != 0:
            fails.append("unmutated export does not replay (exit %d): %s" % (p.returncode, p.stderr[-300:]))

        for name, (tcol, k) in FILES.items():
            for mname, new_lines in mutations(originals[name], tcol, k):
                n += 1
                case = os.path.join(tmp, "%s_%s" % (name.replace(".", "_"), mname))
                os.makedirs(case)
                for other, lines in originals.items():
                    with open(os.path.join(case, other), "w") as f:
                        f.write("\n".join(new_lines if other == name else lines) + "\n")
                d = os.path.join(case, "replay.json")
                with open(d, "w") as f:
                    json.dump(description(case), f)
                out = os.path.join(case, "out")
                p = subprocess.run([winta, "replay", d, "--out", out], capture_output=True, text=True)
                needle = "%s:%d" % (name, k)
                problems = []
                if p.returncode != 2:
                    problems.append("exit %d (want 2)" % p.returncode)
                if needle not in p.stderr:
                    problems.append("stderr lacks %r" % needle)
                if os.path.exists(out):
                    problems.append("output dir created")
                if problems:
                    fails.append("%s/%s: %s\n    stderr: %s" % (name, mname, "; ".join(problems), p.stderr.strip()[:300]))
        print("replayed %d mutated log files (%s)" % (n, ", ".join(FILES)))
    finally:
        cleanup(tmp, "--keep" in sys.argv)
    return report(fails, "ok: every mutated log rejected with exit 2 naming file:line")


if __name__ == "__main__":
    sys.exit(main())
