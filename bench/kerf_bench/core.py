#!/usr/bin/env python3
"""Core of the Kerf benchmark suite (bench/run.sh -> python3 -m kerf_bench). Standard library only.

Generates Peridigm-grammar YAML decks into a temporary folder, runs the kerf binary on them
(serially and with mpirun), parses the timing summary kerf prints to stderr, and writes one CSV
per benchmark; summary() writes the head of summary.md and the sections of a-d.

Benchmarks (see bench/README.md):
  a  Peridigm anchor box: 46^3 points, delta = 3.015 dx, LPS + Critical Stretch, 40 Verlet steps;
     variants without the damage model and with PMB; 1 and 2 ranks.
  b  cost growth with the number of points (~1e4 ... ~3e5, 1e6 in full mode), log-log slopes.
  c  cost growth with delta/dx = 2.015, 3.015, 4.015 at ~3e4 points, slope of time vs bonds.
  d  neighbor search on a large box (100^3 = 1e6 points; 63^3 ~ 2.5e5 with --quick).
"""
import argparse
import csv
import datetime
import math
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

BENCH_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REPO = os.path.dirname(BENCH_DIR)

# Peridigm 1.5 on this machine kind (/work/shared/REFERENCE.md, "Peridigm on this machine kind").
PERIDIGM_RATE = 2.75e7      # directed bond updates per second per core, internal force
PERIDIGM_WALL_S = 21.0      # whole run
PERIDIGM_RSS_MB = 412.0     # peak RSS
PERIDIGM_BONDS = 11.0e6     # directed bonds on the 46^3 box
TARGET_FACTOR = 10.0        # Kerf target: >= 10x Peridigm's rate
TARGET_BYTES_PER_BOND = 16.0
BUSY_LIMIT = 0.3            # other processes' CPUs above which a run is marked as contaminated

DX = 1.0e-3                 # lattice spacing of every box (m)
DENSITY, BULK, SHEAR = 7800.0, 130.0e9, 78.0e9
CRITICAL_STRETCH = 0.01     # the imposed strain stays below 1e-4 here, so no bond breaks

NUM = r"([-+0-9.eE]+|nan|inf)"
RE_POINTS = re.compile(r"kerf: (\d+) points, (\d+) bonds \(" + NUM + r" per point\), (\d+) steps on (\d+) rank")
RE_TIMES = re.compile(r"kerf: setup " + NUM + r" s \(partition \+ neighbor search " + NUM +
                      r" s\), time stepping " + NUM + r" s, internal force " + NUM + r" s")
RE_RATE = re.compile(r"kerf: " + NUM + r" bond updates/s \(" + NUM + r" per rank\), " + NUM +
                     r" bytes per bond, peak RSS " + NUM + r" MB")
RE_DT = re.compile(r"Verlet: dt = " + NUM + r" s \(stable estimate " + NUM + r" s\)")
RE_RECORDS = re.compile(r"kerf: wrote \S+ \((\d+) records?\)")
RE_GNU_WALL = re.compile(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): ([0-9:.]+)")
RE_GNU_RSS = re.compile(r"Maximum resident set size \(kbytes\): (\d+)")

FIELDS = ["bench", "case", "repeat", "attempt", "ranks", "points", "bonds", "bonds_per_point", "horizon_over_dx",
          "steps", "setup_s", "neighbor_s", "stepping_s", "force_s", "time_per_step_s",
          "rate_updates_per_s", "rate_per_rank", "bytes_per_bond", "rss_mb", "wall_s",
          "gnu_time_wall_s", "gnu_time_maxrss_mb", "dt_s", "stable_dt_s", "output_records",
          "load_before", "load_after", "others_cpus_before", "others_cpus_during", "waited_s", "ok", "error"]


# ----------------------------------------------------------------------------------------------
# Decks
# ----------------------------------------------------------------------------------------------
def make_deck(n, ratio=3.015, material="Elastic", damage=True, steps=40, dt=1.0e-7, output=True):
    """A PdQuickGrid box of n^3 points with spacing DX, Peridigm's YAML grammar."""
    length = n * DX
    horizon = ratio * DX
    # Final Time = (steps + 1/2) dt so that floor((final - initial) / dt) = steps exactly.
    final = (steps + 0.5) * dt
    lines = [
        "Peridigm:",
        "  Discretization:",
        '    Type: "PdQuickGrid"',
        '    NeighborhoodType: "Spherical"',
        "    TensorProduct3DMeshGenerator:",
        '      Type: "PdQuickGrid"',
        "      X Origin: 0.0",
        "      Y Origin: 0.0",
        "      Z Origin: 0.0",
        "      X Length: %r" % length,
        "      Y Length: %r" % length,
        "      Z Length: %r" % length,
        "      Number Points X: %d" % n,
        "      Number Points Y: %d" % n,
        "      Number Points Z: %d" % n,
        "  Materials:",
        "    Steel:",
        '      Material Model: "%s"' % material,
        "      Density: %r" % DENSITY,
        "      Bulk Modulus: %r" % BULK,
        "      Shear Modulus: %r" % SHEAR,
    ]
    if damage:
        lines += [
            "  Damage Models:",
            "    Stretch:",
            '      Damage Model: "Critical Stretch"',
            "      Critical Stretch: %r" % CRITICAL_STRETCH,
        ]
    lines += [
        "  Blocks:",
        "    All:",
        '      Block Names: "block_1"',
        '      Material: "Steel"',
    ]
    if damage:
        lines.append('      Damage Model: "Stretch"')
    lines += [
        "      Horizon: %r" % horizon,
        "  Boundary Conditions:",
        "    Kick:",
        '      Type: "Initial Velocity"',
        '      Block: "block_1"',
        '      Coordinate: "x"',
        '      Value: "10.0*x"',
        "  Solver:",
        "    Initial Time: 0.0",
        "    Final Time: %r" % final,
        "    Verlet:",
        "      Fixed dt: %r" % dt,
    ]
    if output:
        # Frequency above the step count: one output record (as in the Peridigm reference deck).
        lines += [
            "  Output:",
            '    Output Filename: "box"',
            "    Output Frequency: 1000",
            "    Output Variables:",
            "      Displacement: true",
        ]
        if damage:
            lines.append("      Damage: true")
    return "\n".join(lines) + "\n"


# ----------------------------------------------------------------------------------------------
# Machine load: how many CPUs other processes keep busy (the cores are shared)
# ----------------------------------------------------------------------------------------------
def cpu_busy_seconds():
    """Busy CPU seconds of the whole machine since boot, from /proc/stat (None when unreadable)."""
    try:
        with open("/proc/stat") as fh:
            v = [int(x) for x in fh.readline().split()[1:]]
    except (OSError, ValueError):
        return None
    # user nice system idle iowait irq softirq steal ...
    busy = v[0] + v[1] + v[2] + sum(v[5:8])
    return busy / float(os.sysconf("SC_CLK_TCK"))


def children_cpu_seconds():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def others_busy(sample_s=1.0):
    """CPUs kept busy by other processes over a short sample (this script sleeps meanwhile)."""
    b0, t0 = cpu_busy_seconds(), time.monotonic()
    if b0 is None:
        return float("nan")
    time.sleep(sample_s)
    return (cpu_busy_seconds() - b0) / (time.monotonic() - t0)


def wait_for_quiet(max_wait_s, threshold=0.3, sample_s=1.0):
    """Wait (at most max_wait_s) until other processes use under `threshold` CPUs; returns
    (CPUs busy in the last sample, seconds waited)."""
    start = time.monotonic()
    busy = others_busy(sample_s)
    while busy > threshold and time.monotonic() - start < max_wait_s:
        time.sleep(2.0)
        busy = others_busy()
    return busy, time.monotonic() - start


# ----------------------------------------------------------------------------------------------
# Running kerf
# ----------------------------------------------------------------------------------------------
class Runner:
    def __init__(self, kerf, tmp, mpirun, gnu_time, timeout, max_wait, retries):
        self.kerf, self.tmp, self.mpirun, self.gnu_time, self.timeout = kerf, tmp, mpirun, gnu_time, timeout
        self.max_wait, self.retries = max_wait, retries
        self.count = 0
        self.log = open(os.path.join(tmp, "runs.log"), "w")

    def runs(self, bench, case, deck_text, ranks=1, repeat=1, extra=None):
        """run(), repeated (at most `retries` more times) while other processes kept more than
        BUSY_LIMIT CPUs busy during the run; every attempt is returned (and goes into the CSV)."""
        rows = []
        for attempt in range(1, self.retries + 2):
            row = self.run(bench, case, deck_text, ranks, repeat, extra)
            row["attempt"] = attempt
            rows.append(row)
            busy = row.get("others_cpus_during", "")
            if not row["ok"] or busy == "" or busy <= BUSY_LIMIT:
                break
        return rows

    def run(self, bench, case, deck_text, ranks=1, repeat=1, extra=None, files=None, analyze=None, wait=True,
            quiet=False, expect_rc=0):
        """One kerf run of deck_text (plus `files`: name -> text, written beside the deck). `analyze`,
        when given, is called as analyze(work_dir, rc, stderr_text) before the Exodus outputs are
        deleted; its dict goes into row["analysis"]. wait=False skips the load wait (for runs whose
        figure is not a time). rc is in row["rc"]."""
        self.count += 1
        work = os.path.join(self.tmp, "%03d_%s_%s_np%d_r%d" % (self.count, bench, case, ranks, repeat))
        os.makedirs(work)
        deck = os.path.join(work, "deck.yaml")
        with open(deck, "w") as f:
            f.write(deck_text)
        for name, text in (files or {}).items():
            with open(os.path.join(work, name), "w") as fh:
                fh.write(text)
        cmd = []
        if self.gnu_time:
            cmd += [self.gnu_time, "-v"]
        if ranks > 1:
            cmd += [self.mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)]
        cmd += [self.kerf, deck, "--output-dir", work]
        row = {k: "" for k in FIELDS}
        row.update(bench=bench, case=case, repeat=repeat, ranks=ranks, ok=0)
        if extra:
            row.update(extra)
        row["load_before"] = "%.2f" % os.getloadavg()[0]
        if not quiet:
            sys.stderr.write("  [%s] %-22s np=%d rep=%d ... " % (bench, case, ranks, repeat))
            sys.stderr.flush()
        busy, waited = wait_for_quiet(self.max_wait if wait else 0.0, sample_s=1.0 if wait else 0.05)
        row["others_cpus_before"], row["waited_s"] = round(busy, 2), round(waited, 1)
        busy0, child0 = cpu_busy_seconds(), children_cpu_seconds()
        start = time.monotonic()
        try:
            p = subprocess.run(cmd, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               timeout=self.timeout, universal_newlines=True)
            out, err, rc = p.stdout, p.stderr, p.returncode
        except subprocess.TimeoutExpired as e:
            out, err, rc = "", "timed out after %d s" % self.timeout, -1
        wall = time.monotonic() - start
        busy1, child1 = cpu_busy_seconds(), children_cpu_seconds()
        if busy0 is not None and wall > 0:
            # machine busy time minus this run's own CPU time, per second of the run
            row["others_cpus_during"] = round(max(0.0, (busy1 - busy0) - (child1 - child0)) / wall, 2)
        row["load_after"] = "%.2f" % os.getloadavg()[0]
        row["wall_s"] = "%.3f" % wall
        self.log.write("=== %s\n$ %s\n--- rc %d, %.3f s\n%s\n%s\n" % (work, " ".join(cmd), rc, wall, out, err))
        self.log.flush()
        row["rc"] = rc
        row["stderr"] = err
        row["work"] = work
        if analyze is not None:
            try:
                row["analysis"] = analyze(work, rc, err)
            except Exception as ex:  # an analysis failure is reported, not fatal to the suite
                row["analysis"] = {"analysis_error": "%s: %s" % (type(ex).__name__, ex)}
        # Outputs stay in the temp dir; remove the bulky ones right away.
        for name in os.listdir(work):
            if name.endswith(".e"):
                os.remove(os.path.join(work, name))
        text = err + "\n" + out
        md = RE_DT.search(text)
        if md:
            row["dt_s"], row["stable_dt_s"] = float(md.group(1)), float(md.group(2))
        m1, m2, m3 = RE_POINTS.search(text), RE_TIMES.search(text), RE_RATE.search(text)
        if rc != 0 or not (m1 and m2 and m3):
            # the last lines of kerf's own stderr (GNU time's report is tab-indented)
            tail = [l for l in err.replace("\r", "\n").splitlines() if l.strip() and not l.startswith("\t")
                    and "Command being timed" not in l and "Command exited" not in l][-3:]
            row["error"] = ("rc %d: " % rc) + " | ".join(tail)[:300]
            if not quiet:
                sys.stderr.write(("exit %d as expected (%s)\n" % (rc, row["error"])) if rc == expect_rc
                                 else "FAILED (%s)\n" % row["error"])
            return row
        row.update(points=int(m1.group(1)), bonds=int(m1.group(2)), bonds_per_point=float(m1.group(3)),
                   steps=int(m1.group(4)), ranks=int(m1.group(5)))
        row.update(setup_s=float(m2.group(1)), neighbor_s=float(m2.group(2)), stepping_s=float(m2.group(3)),
                   force_s=float(m2.group(4)))
        row.update(rate_updates_per_s=float(m3.group(1)), rate_per_rank=float(m3.group(2)),
                   bytes_per_bond=float(m3.group(3)), rss_mb=float(m3.group(4)))
        row["time_per_step_s"] = row["stepping_s"] / row["steps"] if row["steps"] else ""
        mr = RE_RECORDS.search(text)
        row["output_records"] = int(mr.group(1)) if mr else 0
        mw, ms = RE_GNU_WALL.search(err), RE_GNU_RSS.search(err)
        if mw:
            parts = [float(x) for x in mw.group(1).split(":")]
            secs = 0.0
            for x in parts:
                secs = secs * 60 + x
            row["gnu_time_wall_s"] = secs
        if ms:
            # For mpirun this is the largest single process (GNU time cannot sum ranks).
            row["gnu_time_maxrss_mb"] = round(int(ms.group(1)) / 1024.0, 1)
        row["ok"] = 1
        if not quiet:
            sys.stderr.write("%.2e updates/s, force %.3f s, search %.3f s, RSS %.1f MB, wall %.1f s, others %s CPUs\n" % (
                row["rate_updates_per_s"], row["force_s"], row["neighbor_s"], row["rss_mb"], wall,
                row["others_cpus_during"]))
        return row


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        for r in rows:
            w.writerow({k: fmt_csv(r.get(k, "")) for k in FIELDS})


def fmt_csv(v):
    if isinstance(v, float):
        return "%.6g" % v
    return v


# ----------------------------------------------------------------------------------------------
# Statistics in plain python
# ----------------------------------------------------------------------------------------------
def fit_line(xs, ys):
    """Least squares y = a + b x; returns (a, b, r2)."""
    n = len(xs)
    if n < 2:
        return float("nan"), float("nan"), float("nan")
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
    syy = sum((y - my) ** 2 for y in ys)
    if sxx == 0:
        return float("nan"), float("nan"), float("nan")
    b = sxy / sxx
    a = my - b * mx
    r2 = (sxy * sxy) / (sxx * syy) if syy > 0 else 1.0
    return a, b, r2


def loglog_slope(xs, ys):
    pts = [(x, y) for x, y in zip(xs, ys) if x and y and x > 0 and y > 0]
    if len(pts) < 2:
        return float("nan"), float("nan")
    _, b, r2 = fit_line([math.log(x) for x, _ in pts], [math.log(y) for _, y in pts])
    return b, r2


def best_row(rows, key, largest=False):
    """The best successful run of a case: other processes only ever slow a run down, so the
    fastest repeat is the closest to the machine's uncontended speed."""
    good = [r for r in rows if r["ok"]]
    if not good:
        return None
    return (max if largest else min)(good, key=lambda r: r[key])


def median(vals):
    return statistics.median(vals) if vals else float("nan")


def best_per_case(rows, key):
    """One row per (case, ranks), in first-run order: the repeat with the smallest `key`."""
    order, groups = [], {}
    for r in rows:
        k = (r["case"], r["ranks"])
        if k not in groups:
            order.append(k)
            groups[k] = []
        groups[k].append(r)
    return [(k, best_row(groups[k], key), groups[k]) for k in order]


def e(v, digits=3):
    if v == "" or v is None:
        return "n/a"
    if isinstance(v, float) and (math.isnan(v) or math.isinf(v)):
        return "n/a"
    return "%.*e" % (digits - 1, v)


def f(v, digits=2):
    if v == "" or v is None:
        return "n/a"
    if isinstance(v, float) and (math.isnan(v) or math.isinf(v)):
        return "n/a"
    return "%.*f" % (digits, v)


# ----------------------------------------------------------------------------------------------
# Benchmarks
# ----------------------------------------------------------------------------------------------
ANCHOR_CASES = [
    ("lps_critical_stretch", dict(material="Elastic", damage=True), "LPS (`Elastic`) + `Critical Stretch` (the anchor)"),
    ("lps_no_damage", dict(material="Elastic", damage=False), "LPS, no damage model"),
    ("pmb_critical_stretch", dict(material="Elastic Bond Based", damage=True), "PMB (`Elastic Bond Based`) + `Critical Stretch`"),
]


def bench_a(runner, cfg):
    rows = []
    for rep in range(1, cfg.repeat + 1):
        for case, kw, _ in ANCHOR_CASES:
            for ranks in (1, cfg.np):
                deck = make_deck(46, 3.015, steps=40, dt=1.0e-7, output=True, **kw)
                rows.extend(runner.runs("a", case, deck, ranks=ranks, repeat=rep, extra={"horizon_over_dx": 3.015}))
    return rows


def scaling_sizes(quick):
    return [22, 31, 46, 67] if quick else [22, 31, 46, 67, 100]


def bench_b(runner, cfg):
    rows = []
    for rep in range(1, cfg.repeat + 1):
        for n in scaling_sizes(cfg.quick):
            deck = make_deck(n, 3.015, steps=cfg.scaling_steps, dt=5.0e-8, output=False)
            rows.extend(runner.runs("b", "n%d" % n, deck, ranks=1, repeat=rep, extra={"horizon_over_dx": 3.015}))
    return rows


def bench_c(runner, cfg):
    rows = []
    for rep in range(1, cfg.repeat + 1):
        for ratio in (2.015, 3.015, 4.015):
            deck = make_deck(31, ratio, steps=cfg.scaling_steps, dt=5.0e-8, output=False)
            rows.extend(runner.runs("c", "ratio%.3f" % ratio, deck, ranks=1, repeat=rep,
                                   extra={"horizon_over_dx": ratio}))
    return rows


def bench_d(runner, cfg):
    rows = []
    n = 63 if cfg.quick else 100
    for rep in range(1, cfg.repeat + 1):
        for ranks in (1, cfg.np):
            deck = make_deck(n, 3.015, steps=1, dt=5.0e-8, output=False)
            rows.extend(runner.runs("d", "n%d" % n, deck, ranks=ranks, repeat=rep, extra={"horizon_over_dx": 3.015}))
    return rows


# ----------------------------------------------------------------------------------------------
# Summary
# ----------------------------------------------------------------------------------------------
def sh(cmd):
    try:
        return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                              universal_newlines=True, timeout=30).stdout.strip()
    except Exception:
        return ""


def machine_info():
    lscpu = sh(["lscpu"])
    info = {}
    for line in lscpu.splitlines():
        if ":" in line:
            k, v = line.split(":", 1)
            info[k.strip()] = v.strip()
    mem = ""
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemTotal"):
                    mem = "%.1f GiB" % (int(line.split()[1]) / 1024.0 / 1024.0)
    except OSError:
        pass
    return info, mem


def summary(cfg, results, started, finished, tmp, extra_sections=(), extra_files=()):
    info, mem = machine_info()
    commit = sh(["git", "-C", REPO, "rev-parse", "--short", "HEAD"]) or "unknown"
    dirty = sh(["git", "-C", REPO, "status", "--porcelain", "--untracked-files=no"])
    dirty_files = [l.strip().split(None, 1)[-1] for l in dirty.splitlines() if l.strip()]
    kerf_mtime = datetime.datetime.fromtimestamp(os.path.getmtime(cfg.kerf)).strftime("%Y-%m-%d %H:%M:%S")
    L = []
    L.append("# Kerf benchmarks (%s mode)" % ("quick" if cfg.quick else "full"))
    L.append("")
    L.append("| | |")
    L.append("|---|---|")
    L.append("| date | %s (finished %s) |" % (started.strftime("%Y-%m-%d %H:%M:%S"), finished.strftime("%H:%M:%S")))
    L.append("| machine | %s; %s CPU(s), %s core(s) per socket x %s socket(s), %s thread(s) per core; %s RAM |" % (
        info.get("Model name", "?"), info.get("CPU(s)", "?"), info.get("Core(s) per socket", "?"),
        info.get("Socket(s)", "?"), info.get("Thread(s) per core", "?"), mem or "?"))
    built_from = os.environ.get("KERF_COMMIT", "").strip()
    if built_from:
        L.append("| kerf built from | commit `%s` (as given by KERF_COMMIT) |" % built_from)
    L.append("| git commit | `%s` (`git -C %s rev-parse --short HEAD` at run time)%s |" % (commit, REPO, (
        "; working tree differs from it in: %s" % ", ".join("`%s`" % x for x in dirty_files)) if dirty_files else ""))
    L.append("| kerf binary | `%s` (built %s) |" % (cfg.kerf, kerf_mtime))
    L.append("| parallel runs | `%s --allow-run-as-root --oversubscribe -np %d` |" % (os.path.basename(cfg.mpirun), cfg.np))
    L.append("| GNU time | %s |" % (cfg.gnu_time or "not installed (kerf's own RSS figure only)"))
    L.append("| load average at start | %s |" % cfg.load_start)
    L.append("")
    L.append("All figures are parsed from kerf's stderr summary (`rate` = directed bond updates per second in "
             "the internal force = bonds x force evaluations / internal-force wall time, max over ranks; "
             "`bytes/bond` = kerf's bond storage, neighbor ids + per-bond fields, beyond per-point data; "
             "`RSS` = peak RSS summed over ranks). `wall` is the whole run as seen by this script "
             "(process start to exit, mpirun included). The machine's cores are shared: before each run "
             "the script waits (up to %.0f s) for other processes to use under 0.3 CPUs, and every CSV row "
             "records `others_cpus_during`, the CPUs other processes kept busy during that run (from "
             "/proc/stat minus the run's own CPU time); a run during which that exceeded 0.3 CPUs is rerun up to "
             "%d more time(s), all attempts staying in the CSVs." % (cfg.max_wait, cfg.retries))
    L.append("")
    allrows = [r for rows in results.values() for r in rows if r["ok"] and r.get("others_cpus_during", "") != ""]
    if allrows:
        worst = max(allrows, key=lambda r: r["others_cpus_during"])
        L.append("Other processes during the runs: mean %s CPUs, worst %s CPUs (%s %s, %d rank(s)); %d of %d runs "
                 "above %.1f CPUs." % (
            f(sum(r["others_cpus_during"] for r in allrows) / len(allrows), 2), f(worst["others_cpus_during"], 2),
            worst["bench"], worst["case"], worst["ranks"],
            sum(1 for r in allrows if r["others_cpus_during"] > BUSY_LIMIT), len(allrows), BUSY_LIMIT))
        L.append("")
        L.append("In the tables, `others (CPUs)` marked `*` means other processes kept more than %.1f CPUs busy "
                 "during that run, so its times are inflated." % BUSY_LIMIT)
    L.append("")

    def busy_mark(r):
        v = r.get("others_cpus_during", "")
        return "n/a" if v == "" else ("%.2f *" % v if v > BUSY_LIMIT else "%.2f" % v)

    def spread(sel, key, fmt=e):
        vals = [r[key] for r in sel if r["ok"]]
        if len(vals) < 2:
            return ""
        return " (median %s, %s – %s over %d)" % (fmt(median(vals)), fmt(min(vals)), fmt(max(vals)), len(vals))

    if "a" in results:
        rows = results["a"]
        L.append("## a. Peridigm anchor box (46^3 = 97,336 points, delta = 3.015 dx, 40 Verlet steps, one output record)")
        L.append("")
        L.append("Peridigm 1.5 (serial, same scene, LPS + Critical Stretch): %.3g updates/s per core, "
                 "whole run %.0f s, peak RSS %.0f MB. Kerf target: >= %.0fx the rate (%.3g per core), <= %.0f bytes "
                 "per bond. %d repeat(s) per case, plus the reruns of runs disturbed by other processes; each line is "
                 "the fastest run (smallest internal-force time); the per-core column also gives the median and range "
                 "over all runs of the case." % (
                     PERIDIGM_RATE, PERIDIGM_WALL_S, PERIDIGM_RSS_MB, TARGET_FACTOR, TARGET_FACTOR * PERIDIGM_RATE,
                     TARGET_BYTES_PER_BOND, cfg.repeat))
        L.append("")
        L.append("| case | ranks | bonds | rate (updates/s) | per core | per core / Peridigm | "
                 "force (s) | stepping (s) | setup (s) | search (s) | bytes/bond | RSS (MB) | RSS / Peridigm | "
                 "wall (s) | wall / Peridigm | others (CPUs) |")
        L.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
        best = {}
        for case, _, label in ANCHOR_CASES:
            for ranks in sorted(set(r["ranks"] for r in rows)):
                sel = [r for r in rows if r["case"] == case and r["ranks"] == ranks]
                m = best_row(sel, "force_s")
                best[(case, ranks)] = m
                if m is None:
                    L.append("| %s | %d | failed: %s |" % (label, ranks, sel[0]["error"] if sel else "not run"))
                    continue
                L.append("| %s | %d | %d | %s | %s%s | **%s** | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                    label, ranks, m["bonds"], e(m["rate_updates_per_s"]), e(m["rate_per_rank"]),
                    spread(sel, "rate_per_rank"), f(m["rate_per_rank"] / PERIDIGM_RATE, 2) + "x",
                    f(m["force_s"], 3), f(m["stepping_s"], 3), f(m["setup_s"], 3), f(m["neighbor_s"], 3),
                    f(m["bytes_per_bond"], 1), f(m["rss_mb"], 1), f(m["rss_mb"] / PERIDIGM_RSS_MB, 2),
                    f(float(m["wall_s"]), 2), f(float(m["wall_s"]) / PERIDIGM_WALL_S, 2), busy_mark(m)))
        L.append("")
        anchor = best.get(("lps_critical_stretch", 1))
        anchor_np = best.get(("lps_critical_stretch", cfg.np))
        nodmg = best.get(("lps_no_damage", 1))
        if anchor:
            L.append("- Anchor, serial: %s updates/s = **%sx Peridigm** (target %.0fx). Kerf counts %d force "
                     "evaluations (the initial one and one per step); counting only the %d steps gives %s updates/s "
                     "= %sx." % (
                         e(anchor["rate_updates_per_s"]), f(anchor["rate_per_rank"] / PERIDIGM_RATE, 2), TARGET_FACTOR,
                         anchor["steps"] + 1, anchor["steps"], e(anchor["bonds"] * anchor["steps"] / anchor["force_s"]),
                         f(anchor["bonds"] * anchor["steps"] / anchor["force_s"] / PERIDIGM_RATE, 2)))
        if anchor and anchor_np and cfg.np > 1:
            L.append("- Anchor, %d ranks: %s updates/s in all, %s per core = %sx Peridigm per core; parallel "
                     "speed-up of the internal force %s on %d ranks (efficiency %s%%)." % (
                         cfg.np, e(anchor_np["rate_updates_per_s"]), e(anchor_np["rate_per_rank"]),
                         f(anchor_np["rate_per_rank"] / PERIDIGM_RATE, 2), f(anchor["force_s"] / anchor_np["force_s"], 2),
                         cfg.np, f(100.0 * anchor["force_s"] / anchor_np["force_s"] / cfg.np, 0)))
        if anchor:
            L.append("- Memory: %s bytes per bond beyond per-point data (target <= %.0f); peak RSS %s MB (serial) vs "
                     "Peridigm's %.0f MB (%sx), i.e. %s bytes of peak RSS per directed bond, everything included "
                     "(kerf's MB is 2^20 bytes; Peridigm's 412 MB over 11.0 M bonds is %.1f bytes per bond with "
                     "2^20-byte MB, %.1f with 10^6)." % (
                         f(anchor["bytes_per_bond"], 1), TARGET_BYTES_PER_BOND, f(anchor["rss_mb"], 1), PERIDIGM_RSS_MB,
                         f(anchor["rss_mb"] / PERIDIGM_RSS_MB, 2), f(anchor["rss_mb"] * 1048576.0 / anchor["bonds"], 1),
                         PERIDIGM_RSS_MB * 1048576.0 / PERIDIGM_BONDS, PERIDIGM_RSS_MB * 1e6 / PERIDIGM_BONDS))
            L.append("- Whole run, serial: %s s vs Peridigm's %.0f s (%sx faster)%s." % (
                f(float(anchor["wall_s"]), 2), PERIDIGM_WALL_S, f(PERIDIGM_WALL_S / float(anchor["wall_s"]), 2),
                ("; GNU time: %s s wall, %s MB maximum RSS" % (f(anchor["gnu_time_wall_s"], 2),
                                                              f(anchor["gnu_time_maxrss_mb"], 1)))
                if anchor.get("gnu_time_wall_s") not in ("", None) else ""))
        if anchor and anchor.get("dt_s") not in ("", None):
            L.append("- Time step: Fixed dt = %s s, kerf's stable estimate %s s (ratio %s); critical stretch %s, "
                     "well above the strain the 10 x (1/s) velocity field reaches in 40 steps (4e-5)." % (
                         e(anchor["dt_s"]), e(anchor["stable_dt_s"]), f(anchor["dt_s"] / anchor["stable_dt_s"], 2),
                         CRITICAL_STRETCH))
        if anchor and nodmg:
            L.append("- Damage pass cost (serial): internal force %s s with Critical Stretch vs %s s without, "
                     "i.e. %s s = %s%% of the anchor's force time." % (
                         f(anchor["force_s"], 3), f(nodmg["force_s"], 3), f(anchor["force_s"] - nodmg["force_s"], 3),
                         f(100.0 * (anchor["force_s"] - nodmg["force_s"]) / anchor["force_s"], 1)))
        L.append("")

    if "b" in results:
        picked = best_per_case(results["b"], "stepping_s")
        rows = [m for _, m, _ in picked if m]
        L.append("## b. Cost growth with points (delta = 3.015 dx, %d Verlet steps, serial, no output)" % cfg.scaling_steps)
        L.append("")
        L.append("Fastest of %d repeat(s) (and reruns) per box (smallest time stepping)." % cfg.repeat)
        L.append("")
        L.append("| box | points | bonds | bonds/point | time/step (s) | force (s) | search (s) | setup (s) | "
                 "rate (updates/s) | RSS (MB) | others (CPUs) |")
        L.append("|---|---|---|---|---|---|---|---|---|---|---|")
        for (case, _), r, sel in picked:
            if not r:
                L.append("| %s | failed: %s |" % (case, sel[0]["error"]))
                continue
            L.append("| %s^3 | %d | %d | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                case[1:], r["points"], r["bonds"], f(r["bonds_per_point"], 1), e(r["time_per_step_s"]),
                f(r["force_s"], 3), f(r["neighbor_s"], 3), f(r["setup_s"], 3), e(r["rate_updates_per_s"]),
                f(r["rss_mb"], 1), busy_mark(r)))
        L.append("")
        if len(rows) >= 2:
            pts = [r["points"] for r in rows]
            bonds = [r["bonds"] for r in rows]
            L.append("Least-squares slopes of log(cost) against log(points) and log(bonds) (target ~1); R^2 in brackets:")
            L.append("")
            for key, label in (("time_per_step_s", "time per step"), ("force_s", "internal force"),
                               ("neighbor_s", "partition + neighbor search"), ("setup_s", "setup"),
                               ("rss_mb", "peak RSS")):
                sp, r2 = loglog_slope(pts, [r[key] for r in rows])
                sb, r2b = loglog_slope(bonds, [r[key] for r in rows])
                L.append("- %s: **%s** (%s) vs points; %s (%s) vs bonds" % (label, f(sp, 3), f(r2, 4), f(sb, 3), f(r2b, 4)))
            a0, b1, r2 = fit_line(bonds, [r["rss_mb"] * 1048576.0 for r in rows])
            L.append("- linear fit peak RSS = a + b x bonds: a = %s MB, b = %s bytes per bond (R^2 %s); b includes "
                     "the per-point data and any setup transient, both of which grow with the bonds here" % (
                         f(a0 / 1048576.0, 1), f(b1, 1), f(r2, 4)))
            L.append("")
            L.append("Small boxes have more surface points (fewer bonds per point), so slopes against points "
                     "include the growth of bonds per point; the slopes against bonds remove it. RSS includes a "
                     "fixed base (MPI, Trilinos, the binary), which pulls its slope below 1 on small boxes.")
        L.append("")

    if "c" in results:
        picked = best_per_case(results["c"], "stepping_s")
        rows = [m for _, m, _ in picked if m]
        L.append("## c. Cost growth with delta/dx (31^3 = 29,791 points, %d Verlet steps, serial, no output)" % cfg.scaling_steps)
        L.append("")
        L.append("Fastest of %d repeat(s) (and reruns) per horizon (smallest time stepping)." % cfg.repeat)
        L.append("")
        L.append("| delta/dx | bonds | bonds/point | time/step (s) | force (s) | search (s) | rate (updates/s) | "
                 "bytes/bond | RSS (MB) | others (CPUs) |")
        L.append("|---|---|---|---|---|---|---|---|---|---|")
        for (case, _), r, sel in picked:
            if not r:
                L.append("| %s | failed: %s |" % (case, sel[0]["error"]))
                continue
            L.append("| %s | %d | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                f(r["horizon_over_dx"], 3), r["bonds"], f(r["bonds_per_point"], 1), e(r["time_per_step_s"]),
                f(r["force_s"], 3), f(r["neighbor_s"], 3), e(r["rate_updates_per_s"]), f(r["bytes_per_bond"], 1),
                f(r["rss_mb"], 1), busy_mark(r)))
        L.append("")
        if len(rows) >= 2:
            bonds = [r["bonds"] for r in rows]
            st, r2 = loglog_slope(bonds, [r["time_per_step_s"] for r in rows])
            sf, r2f = loglog_slope(bonds, [r["force_s"] for r in rows])
            sn, r2n = loglog_slope(bonds, [r["neighbor_s"] for r in rows])
            L.append("- slope of log(time per step) vs log(bonds): **%s** (R^2 %s); internal force: %s (R^2 %s); "
                     "partition + neighbor search: %s (R^2 %s). Target ~1 (cost proportional to bonds)." % (
                         f(st, 3), f(r2, 4), f(sf, 3), f(r2f, 4), f(sn, 3), f(r2n, 4)))
        L.append("")

    if "d" in results:
        picked = best_per_case(results["d"], "neighbor_s")
        L.append("## d. Neighbor search on a large box (delta = 3.015 dx, one Verlet step)")
        L.append("")
        L.append("Fastest of %d repeat(s) (and reruns) (smallest partition + neighbor search time)." % cfg.repeat)
        L.append("")
        L.append("| box | ranks | points | bonds | partition + neighbor search (s) | setup (s) | RSS (MB) | wall (s) | others (CPUs) |")
        L.append("|---|---|---|---|---|---|---|---|---|")
        for (case, ranks), r, sel in picked:
            if not r:
                L.append("| %s | %d | failed: %s |" % (case, ranks, sel[0]["error"]))
                continue
            L.append("| %s^3 | %d | %d | %d | **%s**%s | %s | %s | %s | %s |" % (
                case[1:], r["ranks"], r["points"], r["bonds"], f(r["neighbor_s"], 3), spread(sel, "neighbor_s", lambda v: f(v, 3)),
                f(r["setup_s"], 3), f(r["rss_mb"], 1), f(float(r["wall_s"]), 2), busy_mark(r)))
        L.append("")
        for (case, ranks), r, sel in picked:
            if r:
                L.append("- %d rank(s): %s points per second of partition + search (%s bonds found per second)." % (
                    r["ranks"], e(r["points"] / r["neighbor_s"]), e(r["bonds"] / r["neighbor_s"])))
        L.append("")

    for lines in extra_sections:
        L.extend(lines)
        L.append("")
    L.append("## Files")
    L.append("")
    for b in sorted(results):
        if b in NAMES:
            L.append("- `%s.csv`: one row per run (all parsed figures, load average before/after)" % NAMES[b])
    for name, what in extra_files:
        L.append("- `%s`: %s" % (name, what))
    L.append("")
    return "\n".join(L) + "\n"


NAMES = {"a": "a_anchor", "b": "b_points", "c": "c_horizon", "d": "d_neighbor_search"}
BENCHES = {"a": bench_a, "b": bench_b, "c": bench_c, "d": bench_d}


