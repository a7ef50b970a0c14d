"""j. Correspondence and machining: the Taylor bar (input_decks/taylor_bar) at each resolution,
error of the final length and impact-face diameter against run time (a Pareto plot, the issue's
"run time against error, later the Taylor bar"); large deformation with no inverted or released
point (a PASS/FAIL line); the zero-energy-mode test of the stabilizations
(regression/correspondence/run_zero_energy.sh), PASS/FAIL; and the orthogonal cutting scene when
it is there (input_decks/orthogonal_cutting/cutting.py), its forces against the measurement.

Each scene runs through its own script, exactly as a user runs it, in the bench's temporary
folder; the scripts' printed figures are parsed here."""
import os
import re
import subprocess
import sys
import time

from . import core

TAYLOR = os.path.join(core.REPO, "input_decks", "taylor_bar", "taylor_bar.py")
CUTTING = os.path.join(core.REPO, "input_decks", "orthogonal_cutting", "cutting.py")
ZERO_ENERGY = os.path.join(core.REPO, "regression", "correspondence", "run_zero_energy.sh")


def variants(quick):
    return ("coarse",) if quick else ("coarse", "medium", "fine")


def _python():
    return "/usr/bin/python3" if os.access("/usr/bin/python3", os.X_OK) else sys.executable


def _run(cmd, cwd, timeout):
    core.wait_for_quiet(30.0)
    start = time.time()
    p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                       timeout=timeout)
    return p.returncode, p.stdout, time.time() - start


def taylor(runner, cfg):
    rows = []
    for v in variants(cfg.quick):
        out = os.path.join(runner.tmp, "j_taylor_" + v)
        rc, text, wall = _run([_python(), TAYLOR, "--variant", v, "--run", "--kerf", cfg.kerf, "--out", out],
                              runner.tmp, cfg.timeout)
        row = {"variant": v, "rc": rc, "wall_s": wall}
        m = re.search(r"run: ([\d.]+) s wall, (\d+) points, (\d+) bonds, (\d+) steps", text)
        if m:
            row.update(kerf_s=float(m.group(1)), points=int(m.group(2)), bonds=int(m.group(3)), steps=int(m.group(4)))
        for key, label in (("length", "final length"), ("diameter", "face diameter")):
            m = re.search(label + r" \(mm\)\s+([\d.]+)\s+([\d.]+)\s+[\d.]+-[\d.]+\s+([+-][\d.]+)%", text)
            if m:
                row[key + "_mm"], row[key + "_err"] = float(m.group(1)), float(m.group(3)) / 100.0
        log = os.path.join(out, "kerf.log")
        released = 0
        if os.path.exists(log):
            for line in open(log, errors="replace"):
                m = re.search(r"(\d+) points carry no correspondence force", line)
                if m:
                    released = max(released, int(m.group(1)))
        row["released_points"] = released
        row["unstable"] = "grows again after its minimum" in text
        row["ok"] = rc == 0 and "length_err" in row
        rows.append(row)
        sys.stderr.write("  [j] taylor %s: %s\n" % (v, {k: row.get(k) for k in ("kerf_s", "length_err", "diameter_err",
                                                                                 "released_points")}))
    return rows


def zero_energy(runner, cfg):
    work = os.path.join(runner.tmp, "j_zero_energy")
    rc, text, wall = _run(["bash", ZERO_ENERGY, cfg.kerf, work], runner.tmp, cfg.timeout)
    return {"rc": rc, "text": text.strip(), "wall_s": wall}


# The cutting runs the bench makes (label: the variant, then the workpiece where it is not
# Ti6Al4V) and their extra options: the coarse one is the test suite's; the full suite adds the
# fine one (dx = h/8) and the extra-fine one (dx = h/16, a 6 h cut on the parallel ranks, about
# 21 min on 2 cores), where the Ti6Al4V chip segments, and the steel's continuous chip beside it.
CUTTING_VARIANTS = {"coarse": [], "fine": [], "xfine": ["--cut-length", "6"],
                    "xfine aisi4340": ["--cut-length", "6", "--material", "aisi4340"]}


def cutting(runner, cfg):
    """The cutting scene's forces and chip form at h = 0.10 mm at each spacing (the quick suite:
    the coarse one only), so the table shows the spacing's effect."""
    if not os.path.exists(CUTTING):
        return None
    runs = []
    for v in ("coarse",) if cfg.quick else tuple(CUTTING_VARIANTS):
        variant = v.split()[0]
        out = os.path.join(runner.tmp, "j_cutting_" + v.replace(" ", "_"))
        extra = CUTTING_VARIANTS[v] + (["--np", str(cfg.np)] if variant == "xfine" else [])
        rc, text, wall = _run([_python(), CUTTING, "--variant", variant, "--h", "0.10", "--run", "--kerf", cfg.kerf,
                               "--out", out] + extra, runner.tmp, cfg.timeout)
        runs.append({"variant": v, "rc": rc, "text": text.strip(), "wall_s": wall})
    return runs


def run(runner, cfg):
    return {"taylor": taylor(runner, cfg), "zero_energy": zero_energy(runner, cfg), "cutting": cutting(runner, cfg)}
