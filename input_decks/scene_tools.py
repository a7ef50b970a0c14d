"""What the scene scripts (taylor_bar/taylor_bar.py, orthogonal_cutting/cutting.py,
lcm_disc_cutter/lcm.py) share: YAML values for the decks they write, the kerf command line on one
or more ranks, the run summary from kerf's log, and reading Kerf's Exodus files through ncdump
(Debian's netcdf-bin; no netCDF4 module needed)."""
import os
import re
import subprocess
import time

import numpy as np


def yaml_value(v):
    """A Python value as a YAML deck value (strings quoted, booleans lower case)."""
    if isinstance(v, str):
        return '"%s"' % v
    if isinstance(v, bool):
        return "true" if v else "false"
    return repr(float(v)) if isinstance(v, float) else str(v)


def ncdump_vars(path, names):
    """{name: 1-D numpy array (or list of strings for char variables)} from `ncdump -v`."""
    text = subprocess.run(["ncdump", "-v", ",".join(names), path], capture_output=True, text=True, check=True).stdout
    data = text[text.index("\ndata:") + 6:]
    out = {}
    for m in re.finditer(r"^ (\w+) =\s*(.*?);\s*$", data, re.S | re.M):
        name, body = m.group(1), m.group(2)
        if name not in names:
            continue
        if '"' in body:
            out[name] = re.findall(r'"([^"]*)"', body)
        else:
            out[name] = np.array([float(v) if v.strip() != "_" else np.nan
                                  for v in body.replace("\n", " ").split(",") if v.strip()])
    return out


def kerf_command(kerf, deck, ranks=1, *options):
    """The command that runs the kerf binary on a deck, under mpirun when ranks > 1 (as root and
    with more ranks than cores allowed, as on the project's CI machines)."""
    cmd = [os.path.abspath(kerf), deck] + list(options)
    if ranks > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-n", str(ranks)] + cmd
    return cmd


def run_kerf(cmd, folder):
    """Runs `cmd` (kerf on a deck) in `folder` with its output in folder/kerf.log; returns the exit
    code, the wall time and the log's text (progress-line carriage returns made newlines)."""
    log_path = os.path.join(folder, "kerf.log")
    start = time.time()
    with open(log_path, "w") as log:
        rc = subprocess.run(cmd, cwd=folder, stdout=log, stderr=subprocess.STDOUT, text=True).returncode
    wall = time.time() - start
    with open(log_path) as log:
        return rc, wall, log.read().replace("\r", "\n")


def run_summary(logtext, wall, expected_dt):
    """One line from kerf's log: wall time, points, bonds, steps, ranks and dt (flagged when it is
    not the dt the script expected, since its output interval was chosen from that)."""
    m_dt = re.search(r"Verlet: dt = (\S+) s", logtext)
    m_steps = re.search(r"kerf: (\d+) points, (\d+) bonds .*?, (\d+) steps on (\d+) rank", logtext)
    info = "%.1f s wall" % wall
    if m_steps:
        info += ", %s points, %s bonds, %s steps on %s rank(s)" % m_steps.groups()
    if m_dt:
        info += ", dt = %s s" % m_dt.group(1)
        if abs(float(m_dt.group(1)) - expected_dt) > 1e-5 * expected_dt:
            info += " (this script expected %.6g s: the output interval may be off)" % expected_dt
    return info
