#!/usr/bin/env python3
"""Keeps only the first time record of an Exodus (netCDF) file, through its CDL text:
    ncdump -p 9,17 IN.e | python3 first_record.py | ncgen -k nc6 -o OUT.e
Made Pals_multipliers_gold.e from Peridigm's Pals_Simple_Shear_gold.e (regression/README.md):
every value of the first record (t = 0) as Peridigm wrote it, to 17 significant digits."""
import re
import sys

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
    return " %s = %s ;" % (name, ", ".join(items[: timed[name]]))

data = re.sub(r"^ (\w+) =\s*(.*?) ;", keep_first, data, flags=re.M | re.S)
sys.stdout.write(header + "\ndata:\n" + data)
