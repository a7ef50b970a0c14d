#!/usr/bin/env python3
"""Keeps one time record (default the first, index 0) of an Exodus (netCDF) file, through its CDL
text:
    ncdump -p 9,17 IN.e | python3 one_record.py [INDEX] | ncgen -k nc6 -o OUT.e
Made Pals_multipliers_gold.e (record 0, t = 0) and ../pals_simple_shear_affine's gold (record 3,
t = 1) from Peridigm's regression/Pals_Simple_Shear gold file: every value of that record as
Peridigm wrote it, to 17 significant digits (regression/README.md)."""
import re
import sys

record = int(sys.argv[1]) if len(sys.argv) > 1 else 0
text = sys.stdin.read()
header, data = text.split("\ndata:\n", 1)
dims = {}
for name, size in re.findall(r"^\s*(\w+) = (\d+) ;", header.split("variables:")[0], re.M):
    dims[name] = int(size)
timed = {}
for name, args in re.findall(r"^\s*(?:double|float|int) (\w+)\(([^)]*)\) ;", header, re.M):
    shape = [a.strip() for a in args.split(",")]
    if shape[0] == "time_step":
        n = 1
        for d in shape[1:]:
            n *= dims[d]
        timed[name] = n

def keep_first(match):
    name, values = match.group(1), match.group(2)
    if name not in timed:
        return match.group(0)
    items = [v.strip() for v in values.replace("\n", " ").split(",")]
    n = timed[name]
    return " %s = %s ;" % (name, ", ".join(items[record * n : (record + 1) * n]))

data = re.sub(r"^ (\w+) =\s*(.*?) ;", keep_first, data, flags=re.M | re.S)
sys.stdout.write(header + "\ndata:\n" + data)
