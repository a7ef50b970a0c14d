#!/usr/bin/env bash
# Zero-energy modes (zero_energy.yaml): the same noisy free block under each stabilization of the
# correspondence model. Writes zero_energy.csv (time, then the block's total Nonuniform_Deformation
# per option) into WORKDIR and asserts:
#   - without stabilization the non-uniform deformation grows from zero to > 1e-6;
#   - Wu Ren and Nonuniform Elastic keep it below 1% of that, and bounded (its largest value in the
#     second half of the run within 2x its value at a quarter of the run);
#   - Littlewood's hourglass force (C = 0.02) is reported, not asserted (it is the weak one).
# usage: run_zero_energy.sh KERF WORKDIR
set -u
kerf=$1 work=$2
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 2
for v in "None|0.0" "Littlewood Hourglass|0.02" "Nonuniform Elastic|0.0" "Wu Ren|0.0"; do
  st="${v%|*}" co="${v#*|}" tag=$(echo "$st" | tr ' ' '_')
  sed "s/STABILIZATION/$st/; s/COEFFICIENT/$co/; s/\"zero_energy\"/\"$tag\"/" "$here/zero_energy.yaml" > "$tag.yaml"
  "$kerf" "$tag.yaml" --quiet || { echo "kerf failed for $st"; exit 1; }
done
PYTHONPATH="$here" python3 - <<'PY'
import sys
import exodus_globals
tags = ["None", "Littlewood_Hourglass", "Nonuniform_Elastic", "Wu_Ren"]
series = {}
for tag in tags:
    t, g = exodus_globals.read(tag + ".e")
    series[tag] = g["Total_Nonuniform_Deformation"]
with open("zero_energy.csv", "w") as f:
    f.write("time," + ",".join(tags) + "\n")
    for k, tk in enumerate(t):
        f.write("%.6g," % tk + ",".join("%.6g" % series[tag][k] for tag in tags) + "\n")
n = len(t)
none_final = series["None"][-1]
ok = none_final > 1e-6
print("none: grows to %.3g (max %.3g)" % (none_final, max(series["None"])))
print("littlewood 0.02: final %.3g (%.2f of none)" % (series["Littlewood_Hourglass"][-1], series["Littlewood_Hourglass"][-1] / none_final))
for tag in ("Nonuniform_Elastic", "Wu_Ren"):
    s = series[tag]
    late, quarter = max(s[n // 2:]), s[n // 4]
    good = late < 0.01 * none_final and late <= 2.0 * quarter
    print("%s: final %.3g (%.2g of none), second-half max %.3g vs quarter %.3g: %s" % (
        tag, s[-1], s[-1] / none_final, late, quarter, "ok" if good else "FAILED"))
    ok = ok and good
sys.exit(0 if ok else 1)
PY
