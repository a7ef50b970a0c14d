"""Layer means of sigma_zz of the column decks (compression.yaml's lattice: 8 x 8 x 24 points of
1 mm, grips = the first and last 3 layers) against the reaction per area, F / A, which every
cross-section must carry. Prints the layer means and the worst relative error over the free layers.
usage: python3 layer_stress.py FILE.e [...]"""
import re, subprocess, sys
NX, NY, NZ, DX = 8, 8, 24, 1e-3
def ncvar(text, name):
    s = text.split(name + " =")[1].split(";")[0]
    return [float(v) for v in s.replace("\n", " ").split(",")]
def read(path):
    text = subprocess.run(["ncdump", path], capture_output=True, universal_newlines=True).stdout
    elem = re.findall(r'"([^"]+)"', text.split("name_elem_var =")[1].split(";")[0])
    glob = re.findall(r'"([^"]+)"', text.split("name_glo_var =")[1].split(";")[0])
    z = ncvar(text, "coordz")
    k = elem.index("Cauchy_StressZZ") + 1
    vals = []
    counts = {1: 3 * 64, 2: 18 * 64, 3: 3 * 64}
    for b in (1, 2, 3):
        v = ncvar(text, "vals_elem_var%deb%d" % (k, b))
        vals.extend(v[-counts[b]:])
    g = ncvar(text, "vals_glo_var")
    gl = {name: g[len(g) - len(glob) + i] for i, name in enumerate(glob)}
    return z, vals, gl
for path in sys.argv[1:]:
    z, s, g = read(path)
    A = (NX * DX) * (NY * DX)
    ref = g["Top_ReactionZ"] / A
    layers = []
    for l in range(NZ):
        vals = [s[i] for i in range(len(z)) if abs(z[i] - (l + 0.5) * DX) < 1e-9]
        layers.append(sum(vals) / len(vals))
    free = layers[3:NZ - 3]
    err = [abs(abs(v) - abs(ref)) / abs(ref) for v in free]
    print("%s: F/A = %.4g MPa, layer means (MPa): %s" % (path, ref / 1e6, " ".join("%.0f" % (v / 1e6) for v in layers)))
    print("worst %.4f middle %.4f" % (max(err), max(err[6:12])))
