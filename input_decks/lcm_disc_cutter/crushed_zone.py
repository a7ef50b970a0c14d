#!/usr/bin/python3
"""How deep the cut disturbs the rock: reads a run's Exodus file (lcm.e) at its last record and,
for the points the disc has passed (reference x in X0..X1 of the block's length) and under its tip
(|y - the line of cut| < half the tip width), prints per layer of points the fraction that moved
more than one spacing (crushed rock carried away or thrown out) and their mean damage, and the
disturbed depth: the bottom of the deepest layer where at least half of them moved that far.

  /usr/bin/python3 crushed_zone.py [--from 0.25] [--to 0.5] RUN [RUN ...]

The reader is scipy's NetCDF-3 one (Kerf writes 64-bit-offset Exodus files); scripts/setup.sh
--bench-tools installs python3-scipy.
"""
import argparse, itertools, os, re, sys

import numpy as np
import scipy.io


def variable_names(f, var):
    """An Exodus name list (name_nod_var, name_elem_var) as strings."""
    return ["".join(c.decode() for c in row).strip("\0 ") for row in f.variables[var][:]]


def disc_line_and_tip(run):
    """The disc's line of cut y (m; Position Y, 0 when absent) and its tip width (m) from the run's deck."""
    with open(os.path.join(run, "lcm.yaml")) as f:
        after = f.read().split("\n    Disc:\n", 1)[1].splitlines()
    disc = "\n".join(itertools.takewhile(lambda line: line.startswith("      "), after))  # its own lines
    value = lambda key: re.search(r'^\s+%s: "?([-0-9.e+]+)"?\s*$' % key, disc, re.M)
    y = value("Position Y")
    return (float(y.group(1)) if y else 0.0), float(value("Tip Width").group(1))


def crushed_zone(run, x_from=0.25, x_to=0.5):
    """Rows (depth of the layer's centres in m, points, fraction moved > dx, mean damage) from the
    top layer down, and the disturbed depth (m; 0 if no layer has half its points moved)."""
    f = scipy.io.netcdf_file(os.path.join(run, "lcm.e"), "r", mmap=False)
    x, y, z = (np.array(f.variables[c][:]) for c in ("coordx", "coordy", "coordz"))
    last = f.variables["time_whole"].shape[0] - 1
    names, elem = variable_names(f, "name_nod_var"), variable_names(f, "name_elem_var")
    u = np.array([f.variables["vals_nod_var%d" % (names.index("Displacement" + c) + 1)][last] for c in "XYZ"])
    damage = np.array(f.variables["vals_elem_var%deb1" % (elem.index("Damage") + 1)][last])
    f.close()
    xs = np.unique(x)
    dx = xs[1] - xs[0]
    lx = xs[-1] - xs[0] + dx
    top = z.max() + dx / 2
    moved = np.sqrt((u ** 2).sum(axis=0)) > dx
    y_cut, tip = disc_line_and_tip(run)
    under = (x >= xs[0] - dx / 2 + x_from * lx) & (x <= xs[0] - dx / 2 + x_to * lx) & (np.abs(y - y_cut) < tip / 2)
    rows, disturbed = [], 0.0
    for layer in np.unique(z[under])[::-1]:
        m = under & np.isclose(z, layer, rtol=0, atol=dx / 4)
        share = moved[m].mean()
        rows.append((top - layer, int(m.sum()), share, damage[m].mean()))
        if share >= 0.5:
            disturbed = top - layer + dx / 2
    return rows, disturbed, dx


def main():
    a = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    a.add_argument("runs", nargs="+", metavar="RUN")
    a.add_argument("--from", dest="x_from", type=float, default=0.25, help="start of the cut's part read (x / lx)")
    a.add_argument("--to", dest="x_to", type=float, default=0.5, help="its end (x / lx)")
    args = a.parse_args()
    if not 0.0 <= args.x_from < args.x_to <= 1.0:
        a.error("--from %g --to %g: expected 0 <= from < to <= 1" % (args.x_from, args.x_to))
    for run in args.runs:
        if not os.path.exists(os.path.join(run, "lcm.e")):
            sys.exit("%s: no lcm.e (the run's Exodus file)" % run)
        rows, disturbed, dx = crushed_zone(run, args.x_from, args.x_to)
        print("%s: disturbed to %.2f mm deep (dx %.2f mm); per layer under the tip, x in %g-%g lx:"
              % (run, 1e3 * disturbed, 1e3 * dx, args.x_from, args.x_to))
        for depth, n, frac, dmg in rows:
            if dmg < 0.01 and frac == 0.0:
                break
            print("  depth %6.2f mm: %4d points, %3.0f %% moved more than dx, mean damage %.2f"
                  % (1e3 * depth, n, 100 * frac, dmg))


if __name__ == "__main__":
    main()
