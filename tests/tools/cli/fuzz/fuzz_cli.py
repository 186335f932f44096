#!/usr/bin/python3
"""Black-box mutational fuzzer of `winta validate` (issue 9): no clang build needed, so it runs
against any winta binary. Mutates the bundled scenarios (byte edits, tricky number literals,
type swaps, random keys) and flags every input for which winta
  * exits with anything but 0 (valid) or 2 (bad input), e.g. 1 = uncaught exception, or a signal,
  * exits 2 without naming the file.
Seeded (--seed), so a finding is reproducible; failing inputs are kept in --artifacts DIR.

--inputs N stops after N inputs (a fixed seed and count make the run reproducible, as in ctest
cli_fuzz_validate); --seconds S after S seconds, whichever comes first.

usage: fuzz_cli.py WINTA_BINARY SCENARIOS_DIR [--seconds S] [--inputs N] [--seed N] [--artifacts DIR]
"""
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time

TRICKY = ["NaN", "Infinity", "-Infinity", "1e308", "-1e308", "1e999", "-0", "0", "-1", "1e-320",
          "18446744073709551616", "9223372036854775807", "-9223372036854775809", "4294967296",
          "true", "null", "\"\"", "\"x\"", "[]", "{}", "[1]", "[[0,0]]", "{\"uniform\":[1,0]}", "0.5",
          "2", "3", "1e5", "\"\\u0000\"", "\"../../etc/passwd\""]
KEYS = ["name", "duration_s", "extends", "outages", "start_s", "duration_s", "waypoints", "type",
        "vary", "uniform", "window_size", "preset", "model", "bogus", "", "seed", "runs"]


def mutate(text, rng):
    s = text
    for _ in range(rng.randint(1, 4)):
        op = rng.randrange(7)
        if op == 0 and s:  # byte flip
            i = rng.randrange(len(s))
            s = s[:i] + chr(rng.randrange(32, 127)) + s[i + 1:]
        elif op == 1 and s:  # delete a range
            i = rng.randrange(len(s)); j = min(len(s), i + rng.randint(1, 40))
            s = s[:i] + s[j:]
        elif op == 2 and s:  # duplicate a range
            i = rng.randrange(len(s)); j = min(len(s), i + rng.randint(1, 80))
            s = s[:j] + s[i:j] + s[j:]
        elif op in (3, 4):  # replace a number / literal value
            vals = list(re.finditer(r'(?<=: )(-?[0-9][0-9.eE+-]*|true|false|"[^"]*")', s))
            if vals:
                m = rng.choice(vals)
                s = s[:m.start()] + rng.choice(TRICKY) + s[m.end():]
        elif op == 5:  # insert a key into some object
            opens = [m.end() for m in re.finditer(r"\{", s)]
            if opens:
                i = rng.choice(opens)
                s = s[:i] + '"%s": %s, ' % (rng.choice(KEYS), rng.choice(TRICKY)) + s[i:]
        else:  # truncate
            s = s[: rng.randrange(len(s) + 1)]
    return s


def main():
    a = sys.argv[1:]
    winta, sdir = os.path.abspath(a[0]), os.path.abspath(a[1])
    secs = float(a[a.index("--seconds") + 1]) if "--seconds" in a else 60.0
    max_inputs = int(a[a.index("--inputs") + 1]) if "--inputs" in a else None
    seed = int(a[a.index("--seed") + 1]) if "--seed" in a else 1
    art = a[a.index("--artifacts") + 1] if "--artifacts" in a else None
    rng = random.Random(seed)
    tmp = tempfile.mkdtemp(prefix="winta_fuzzcli_")
    shutil.copytree(sdir, os.path.join(tmp, "scenarios"))
    base = os.path.join(tmp, "scenarios")
    seeds = []
    for d, _, files in os.walk(base):
        for f in files:
            if f.endswith(".json"):
                seeds.append((d, open(os.path.join(d, f)).read()))
    n, rcs, findings = 0, {}, []
    t_start = time.time()
    t_end = t_start + secs
    try:
        while time.time() < t_end and (max_inputs is None or n < max_inputs):
            d, text = rng.choice(seeds)
            mut = mutate(text, rng)
            path = os.path.join(d, "fuzz_input.json")
            with open(path, "w") as f:
                f.write(mut)
            p = subprocess.run([winta, "validate", path], stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=60)
            n += 1
            rcs[p.returncode] = rcs.get(p.returncode, 0) + 1
            err = p.stderr.decode("utf-8", "replace")
            bad = None
            if p.returncode not in (0, 2):
                bad = "exit %d: %s" % (p.returncode, err.strip()[:300])
            elif p.returncode == 2 and "fuzz_input.json" not in err and ".json" not in err:
                bad = "exit 2 without a file name: %s" % err.strip()[:300]
            if bad:
                findings.append(bad)
                if art:
                    os.makedirs(art, exist_ok=True)
                    with open(os.path.join(art, "finding_%03d.json" % len(findings)), "w") as f:
                        f.write(mut)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("fuzz_cli: %d inputs in %.0f s, exit codes %s, %d findings" % (n, time.time() - t_start, rcs, len(findings)))
    if n == 0:
        print("fuzz_cli: no input was run")
        return 1
    uniq = sorted(set(re.sub(r"[0-9.e+-]{3,}", "#", f) for f in findings))
    for f in uniq[:20]:
        print("  ", f)
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
