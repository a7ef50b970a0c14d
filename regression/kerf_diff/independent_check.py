#!/usr/bin/env python3
"""Checks kerf-diff against a second, independent reading of the same two Exodus files.

The files are read here with netCDF's own `ncdump -p 9,17` (every digit; not the Exodus library
kerf-diff uses),
points are matched by their id maps, and the worst absolute difference of each variable is
computed and compared with the worst difference kerf-diff reports.

usage: independent_check.py KERF_DIFF FILE1 FILE2 VARIABLE...
  VARIABLE: a nodal component (DisplacementX) or an element variable (Dilatation).
Exit 0 when both readings agree for every variable, 1 otherwise.
"""
import re
import subprocess
import sys
import tempfile


def read(path):
    text = subprocess.run(["ncdump", "-p", "9,17", path], check=True, capture_output=True, text=True).stdout
    data = text[text.index("\ndata:"):]

    def array(name, kind=float):
        m = re.search(r"\n %s =\s*(.*?);" % re.escape(name), data, re.S)
        if not m:
            return None
        body = m.group(1)
        if kind is str:
            return [s.split("\0")[0] for s in re.findall(r'"((?:[^"\\]|\\.)*)"', body)]
        return [kind(v) for v in re.split(r"[,\s]+", body.strip()) if v]

    def count(dim):
        m = re.search(r"\b%s = (\d+) ;" % dim, text)
        return int(m.group(1)) if m else 0

    steps = len(array("time_whole") or [])
    nodes = array("node_num_map", int) or list(range(1, count("num_nodes") + 1))
    elems = array("elem_num_map", int) or list(range(1, count("num_elem") + 1))
    values = {}
    for k, name in enumerate(array("name_nod_var", str) or [], start=1):
        flat = array("vals_nod_var%d" % k)
        n = len(nodes)
        values[name] = [dict(zip(nodes, flat[s * n:(s + 1) * n])) for s in range(steps)]
    blocks = count("num_el_blk")
    for k, name in enumerate(array("name_elem_var", str) or [], start=1):
        per_step = [dict() for _ in range(steps)]
        first = 0
        for b in range(1, blocks + 1):
            n = count("num_el_in_blk%d" % b)
            flat = array("vals_elem_var%deb%d" % (k, b)) or []
            for s in range(steps):
                per_step[s].update(zip(elems[first:first + n], flat[s * n:(s + 1) * n]))
            first += n
        values[name] = per_step
    return values


def worst_by_kerf_diff(kerf_diff, f1, f2, names, values):
    nodal = [n for n in names if n in values and isinstance(values[n], list) and n[-1] in "XYZ"]
    with tempfile.NamedTemporaryFile("w", suffix=".comp", delete=False) as comp:
        comp.write("NODAL VARIABLES absolute 1.0E300\n")
        for n in names:
            if n in nodal:
                comp.write("\t%s\n" % n)
        comp.write("ELEMENT VARIABLES absolute 1.0E300\n")
        for n in names:
            if n not in nodal:
                comp.write("\t%s\n" % n)
    out = subprocess.run([kerf_diff, "-f", comp.name, f1, f2], capture_output=True, text=True).stdout
    worst = {}
    for line in out.splitlines():
        t = line.split()
        if len(t) >= 6 and t[0] in ("nodal", "element") and t[1] in names:
            worst[t[1]] = float(t[5])
    return worst, out


def main(argv):
    kerf_diff, f1, f2, names = argv[1], argv[2], argv[3], argv[4:]
    a, b = read(f1), read(f2)
    reported, table = worst_by_kerf_diff(kerf_diff, f1, f2, names, a)
    bad = 0
    for name in names:
        if name not in a or name not in b or name not in reported:
            print("%s: missing (ncdump: %s/%s, kerf-diff: %s)" % (name, name in a, name in b, name in reported))
            bad += 1
            continue
        mine = max(abs(x[i] - y[i]) for x, y in zip(a[name], b[name]) for i in x)
        agree = abs(mine - reported[name]) <= 1e-6 * max(mine, 1e-300)
        print("%-16s ncdump reading %.6e   kerf-diff %.6e   %s" % (name, mine, reported[name], "agree" if agree else "DISAGREE"))
        bad += not agree
    if bad:
        print(table)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
