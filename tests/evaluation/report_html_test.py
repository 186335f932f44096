#!/usr/bin/python3
"""`winta report` end to end, read as a reader would: a short real batch -> report.md + report.html,
the HTML rendered by headless Chromium (Debian's `chromium`).

Usage: report_html_test.py WINTA_BINARY   (cwd = source dir); exit 77 (skipped) without chromium.
Checks:
  1. labels: winta's own names; a peer program's name only in parentheses as a reference;
  2. paired table: "identical in k of n runs" with k, n recomputed from runs.jsonl, and no p-value
     where k == n;
  3. WinTA-GIL decisions: the timeline's counts of windows / injections / refusals (from the run's
     events.jsonl) equal that run's winta_* counters in runs.jsonl; the batch table lists them;
  4. the heading figure's caption states how many runs have series and how to save all;
  5. report.html is self-contained (no http(s) reference, every figure a data: URI), Chromium
     renders it (DOM holds the tables and images), clicking a table header sorts the rows, and a
     full-page screenshot has the requested size and is not blank.
"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

WINTA = os.path.abspath(sys.argv[1])
SCEN = "scenarios/default.json"  # ~2 s a run; its WinTA-GIL evaluates windows, injects and refuses
RUNS = 4
SERIES = 3  # fewer than RUNS: the caption must say so and how to save all
failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)


def run(args):
    p = subprocess.run(args, capture_output=True, text=True, timeout=900)
    check(p.returncode == 0, "%s: exit %d\n%s%s" % (" ".join(args), p.returncode, p.stdout[-2000:], p.stderr[-2000:]))
    return p


def find_chromium():
    for c in ("chromium", "chromium-browser"):
        p = shutil.which(c)
        if p:
            return p
    return None


def render(chromium, html_path, out_png, extra_js=None, size=(1200, 2400)):
    """--dump-dom after the page's scripts ran (and extra_js, appended to a copy) + a screenshot."""
    page = html_path
    if extra_js:
        page = html_path[:-5] + "_probe.html"
        with open(html_path) as f, open(page, "w") as g:
            g.write(f.read().replace("</body>", "<script>%s</script></body>" % extra_js))
    base = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
            "--no-first-run", "--user-data-dir=" + os.path.dirname(out_png) + "/chromium_profile"]
    dom = subprocess.run(base + ["--dump-dom", "file://" + page], capture_output=True, text=True, timeout=120)
    shot = subprocess.run(base + ["--screenshot=" + out_png, "--window-size=%d,%d" % size, "--hide-scrollbars",
                                  "file://" + page], capture_output=True, text=True, timeout=120)
    return dom, shot


tmp = tempfile.mkdtemp(prefix="winta_report_html_")
try:
    out = tmp + "/batch"
    run([WINTA, "mc", SCEN, "--runs", str(RUNS), "--threads", "2", "--quiet", "--set",
         "monte_carlo.series_runs=%d" % SERIES, "--out", out])
    run([WINTA, "report", out])
    md = open(out + "/report.md").read() if os.path.exists(out + "/report.md") else ""
    runs = [json.loads(l) for l in open(out + "/runs.jsonl") if l.strip()]
    summary = json.load(open(out + "/summary.json"))

    # 1. labels
    for peer in ("Fast-LIO", "KF-GINS", "RTKLIB"):
        for m in re.finditer(re.escape(peer), md):
            before = md[max(0, m.start() - 40):m.start()]
            check("(" in before and ")" not in before.split("(")[-1], "peer name %s outside a reference: ...%s%s" %
                  (peer, before, md[m.start():m.end() + 10]))
    check("GNSS/INS EKF (KF-GINS-style)" in md, "report.md: no 'GNSS/INS EKF (KF-GINS-style)' label")

    # 2. paired table: identical in k of n runs, no p-value where k == n
    rows = [l for l in md.splitlines() if "identical in " in l and l.startswith("| ")]
    check(rows, "report.md: no paired row says 'identical in k of n runs'")
    labels = {m["label"]: m["id"] for m in json.load(open("evaluation/method_labels.json"))["methods"]}
    for l in rows:
        c = [x.strip() for x in l.strip("|").split("|")]
        other, metric, n = labels.get(c[0]), c[1], int(c[2])
        k_txt = re.match(r"identical in (\d+) of (\d+) runs", c[3])
        check(k_txt is not None, "paired row: %s" % l)
        if not k_txt or other is None:
            continue
        k = int(k_txt.group(1))
        vals = [(r["methods"]["winta_gil"].get(metric), r["methods"][other].get(metric)) for r in runs
                if not r["methods"]["winta_gil"].get("failed") and not r["methods"][other].get("failed")]
        vals = [(a, b) for a, b in vals if isinstance(a, float) and isinstance(b, float)]
        check(n == len(vals) and k == sum(a == b for a, b in vals), "paired row %s: runs.jsonl gives %d of %d" %
              (l, sum(a == b for a, b in vals), len(vals)))
        check((c[4] == "--") == (k == n), "paired row %s: a p-value must be left out exactly when k == n" % l)

    # 3. decisions: the timeline's counts (events.jsonl) == the run's counters (runs.jsonl)
    cap = re.search(r"WinTA-GIL in run (\d+) .*?: (\d+) windows evaluated, (\d+) injected, (\d+) refused", md)
    check(cap is not None, "report.md: no WinTA-GIL timeline caption")
    if cap:
        r = next(x for x in runs if str(x["run"]) == cap.group(1))["methods"]["winta_gil"]
        got = tuple(int(cap.group(i)) for i in (2, 3, 4))
        want = (int(r["winta_windows"]), int(r["winta_injections"]), int(r["winta_rejections"]))
        check(got == want, "timeline counts %s != runs.jsonl %s" % (got, want))
        check(want[0] > 0, "the representative run evaluated no window: the scenario is too short to test this")
    for f in ("heading_error_vs_time", "winta_decisions_timeline", "winta_decisions_batch"):
        check(os.path.getsize(out + "/figures/%s.png" % f) > 5000 if os.path.exists(out + "/figures/%s.png" % f)
              else False, "missing figure " + f)
    check("| WinTA-GIL | %d |" % RUNS in md, "report.md: decisions table has no WinTA-GIL row over %d runs" % RUNS)
    check("skipped" not in md, "report.md: a step was skipped:\n" + md[md.find("## Notes"):])

    # 4. series caption
    check(len(os.listdir(out + "/series")) == SERIES, "series/: expected %d runs" % SERIES)
    check("%d of the batch's %d runs have saved time series" % (SERIES, RUNS) in md and
          "--set monte_carlo.series_runs=%d" % RUNS in md, "heading figure caption: series count")
    check("median over %d runs" % SERIES in md, "heading figure caption: not 'median over %d runs'" % SERIES)

    # 4b. a `winta run` directory: one run's figures, its decisions against its metrics.json
    one = tmp + "/one_run"
    run([WINTA, "run", SCEN, "--seed", "5", "--out", one])
    run([WINTA, "report", one])
    one_md = open(one + "/report.md").read() if os.path.exists(one + "/report.md") else ""
    cap1 = re.search(r"WinTA-GIL in run one_run: (\d+) windows evaluated, (\d+) injected, (\d+) refused", one_md)
    check(cap1 is not None, "report of a run dir: no timeline caption:\n" + one_md[:800])
    if cap1:
        r = json.load(open(one + "/metrics.json"))["methods"]["winta_gil"]
        check(tuple(int(cap1.group(i)) for i in (1, 2, 3)) ==
              (int(r["winta_windows"]), int(r["winta_injections"]), int(r["winta_rejections"])),
              "run dir timeline counts %s != metrics.json" % (cap1.groups(),))
    check(os.path.exists(one + "/figures/heading_error_vs_time.png") and "skipped" not in one_md,
          "report of a run dir: missing heading figure or a skipped step")

    # 5. report.html
    page = out + "/report.html"
    html = open(page).read()
    check(not re.search(r"(src|href)=\"(https?:)?//", html), "report.html refers to the network")
    imgs = re.findall(r'<img [^>]*src="([^"]{0,30})', html)
    pngs = [f for f in os.listdir(out + "/figures") if f.endswith(".png")]
    check(len(imgs) == len(pngs) and all(s.startswith("data:image/png;base64,") for s in imgs),
          "report.html: %d images (%s...), %d PNGs" % (len(imgs), imgs[:1], len(pngs)))
    chromium = find_chromium()
    if chromium is None:
        print("report_html_test: SKIPPED the Chromium part: no chromium on PATH (apt-get install chromium; "
              "tools/setup.sh installs it)")
        if failures:
            print("\n".join("FAIL: " + f for f in failures))
            sys.exit(1)
        sys.exit(77)
    # click the "runs" header of the decisions table twice (descending), report the first column
    probe = """
      var t = Array.from(document.querySelectorAll("table.sortable")).find(function (t) {
        return t.tHead.rows[0].cells[0].textContent === "method" && t.tHead.rows[0].cells[2] &&
               t.tHead.rows[0].cells[2].textContent === "windows"; });
      var order = [];
      if (t) { var th = t.tHead.rows[0].cells[2]; th.click(); th.click();
               order = Array.from(t.tBodies[0].rows).map(function (r) { return r.cells[2].textContent; }); }
      document.body.setAttribute("data-sorted", order.join(";"));
      document.body.setAttribute("data-images", Array.from(document.images).filter(function (i) {
        return i.complete && i.naturalWidth > 100; }).length);
    """
    shot = tmp + "/shot.png"
    dom, sh = render(chromium, page, shot, probe)
    check(dom.returncode == 0 and "<table" in dom.stdout, "chromium --dump-dom failed: %s" % dom.stderr[-1500:])
    check("WinTA-GIL decisions per run" in dom.stdout, "rendered DOM lacks the decisions section")
    m = re.search(r'data-sorted="([^"]*)"', dom.stdout)
    check(m is not None and m.group(1), "sort probe did not run: %s" % (m.group(0) if m else dom.stdout[:300]))
    if m and m.group(1):
        v = [float(x) for x in m.group(1).split(";")]
        check(v == sorted(v, reverse=True), "two clicks on 'windows' did not sort descending: %s" % v)
    m = re.search(r'data-images="(\d+)"', dom.stdout)
    check(m is not None and int(m.group(1)) == len(pngs), "decoded images in Chromium: %s of %d" %
          (m.group(1) if m else None, len(pngs)))
    check(sh.returncode == 0 and os.path.exists(shot), "chromium --screenshot failed: %s" % sh.stderr[-1500:])
    if os.path.exists(shot):
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.image as mpimg
        img = mpimg.imread(shot)
        check(img.shape[1] == 1200 and img.shape[0] == 2400, "screenshot size %s, expected 2400 x 1200" % (img.shape,))
        # not a blank page: text and figures give many distinct colours and a good share of non-white
        flat = (img[:, :, :3] * 255).astype(int).reshape(-1, 3)
        nonwhite = (flat.sum(axis=1) < 740).mean()
        colours = len({tuple(x) for x in flat[::97]})
        check(nonwhite > 0.05 and colours > 50, "screenshot looks blank: %.3f non-white, %d colours" %
              (nonwhite, colours))
        check(os.path.getsize(shot) > 50000, "screenshot only %d bytes" % os.path.getsize(shot))
finally:
    shutil.rmtree(tmp, ignore_errors=True)

if failures:
    print("\n".join("FAIL: " + f for f in failures))
    sys.exit(1)
print("report_html_test: all passed")
