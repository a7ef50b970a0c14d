"""Draws docs/figures/correspondence_compression.png: the compression scene (compression.yaml)
under each stabilization of the correspondence model, as the lateral displacement u_x and the
axial stress sigma_zz on the mid-plane y = 4 mm at the end, and prints the total non-uniform
deformation of the column's free part for each option.
With --zero-energy CSV (the zero_energy.csv that run_zero_energy.sh writes) it also draws
docs/figures/correspondence_zero_energy.png, the non-uniform deformation of the noisy free block
against time for each option.
usage: /usr/bin/python3 hourglass_picture.py KERF WORKDIR [--zero-energy CSV]"""
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
OPTIONS = [("None", "0.0"), ("Littlewood Hourglass", "0.02"), ("Wu Ren", "0.0")]
NX, NY, NZ, DX = 8, 8, 24, 1.0e-3


def column(path):
    with open(path, "w") as f:
        for k in range(NZ):
            for j in range(NY):
                for i in range(NX):
                    block = 1 if k < 3 else (3 if k >= NZ - 3 else 2)
                    f.write("%.6g %.6g %.6g %d %.6g\n" % ((i + .5) * DX, (j + .5) * DX, (k + .5) * DX, block, DX ** 3))


def ncvar(text, name):
    s = text.split(name + " =")[1].split(";")[0]
    return [float(v) for v in s.replace("\n", " ").split(",")]


def last_record(path):
    text = subprocess.run(["ncdump", path], capture_output=True, universal_newlines=True, check=True).stdout
    nodal = re.findall(r'"([^"]+)"', text.split("name_nod_var =")[1].split(";")[0])
    elem = re.findall(r'"([^"]+)"', text.split("name_elem_var =")[1].split(";")[0])
    glob = re.findall(r'"([^"]+)"', text.split("name_glo_var =")[1].split(";")[0])
    x, y, z = ncvar(text, "coordx"), ncvar(text, "coordy"), ncvar(text, "coordz")
    n = len(x)
    out = {"x": x, "y": y, "z": z}
    for k, name in enumerate(nodal):
        out[name] = ncvar(text, "vals_nod_var%d" % (k + 1))[-n:]
    for k, name in enumerate(elem):  # blocks in order; element ids follow the node order here
        vals = []
        for b in (1, 2, 3):
            v = ncvar(text, "vals_elem_var%deb%d" % (k + 1, b))
            count = sum(1 for kk in range(NZ) for j in range(NY) for i in range(NX)
                        if (1 if kk < 3 else (3 if kk >= NZ - 3 else 2)) == b)
            vals.extend(v[-count:])
        out[name] = vals
    g = ncvar(text, "vals_glo_var")
    for k, name in enumerate(glob):
        out[name] = g[len(g) - len(glob) + k]
    return out


def zero_energy_plot(csv, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = [line.strip().split(",") for line in open(csv) if line.strip()]
    names, data = rows[0], [[float(v) for v in r] for r in rows[1:]]
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for k, name in enumerate(names[1:], start=1):
        ax.semilogy([r[0] * 1e6 for r in data[1:]], [max(r[k], 1e-30) for r in data[1:]], label=name.replace("_", " "))
    ax.set_xlabel("time (us)")
    ax.set_ylabel("sum of Nonuniform_Deformation")
    ax.set_title("Free block with random initial velocities: zero-energy modes")
    ax.legend()
    fig.tight_layout()
    os.makedirs(os.path.dirname(png), exist_ok=True)
    fig.savefig(png, dpi=110)
    print("wrote", png)


def main():
    kerf, work = sys.argv[1], sys.argv[2]
    figures = os.path.normpath(os.path.join(HERE, "..", "..", "docs", "figures"))
    png = os.path.join(figures, "correspondence_compression.png")
    if "--zero-energy" in sys.argv:
        zero_energy_plot(sys.argv[sys.argv.index("--zero-energy") + 1], os.path.join(figures, "correspondence_zero_energy.png"))
    os.makedirs(work, exist_ok=True)
    column(os.path.join(work, "column.txt"))
    template = open(os.path.join(HERE, "compression.yaml")).read()
    results = []
    for stab, coeff in OPTIONS:
        tag = stab.replace(" ", "_")
        deck = template.replace("STABILIZATION", stab).replace("COEFFICIENT", coeff).replace(
            '"compression"', '"%s"' % tag)
        with open(os.path.join(work, tag + ".yaml"), "w") as f:
            f.write(deck)
        subprocess.run([kerf, tag + ".yaml", "--quiet"], cwd=work, check=True)
        r = last_record(os.path.join(work, tag + ".e"))
        results.append((stab, coeff, r))
        print("%-22s total non-uniform deformation %.3e" % (stab, r["Total_Nonuniform_Deformation"]))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, len(results), figsize=(3.2 * len(results), 7.5), sharey=True)
    for col, (stab, coeff, r) in enumerate(results):
        mid = [i for i in range(len(r["x"])) if abs(r["y"][i] - 4.5e-3) < 1e-6]  # the plane j = 4
        for row, (name, label, scale) in enumerate((("DisplacementX", "u_x (um)", 1e6),
                                                     ("Cauchy_StressZZ", "sigma_zz (MPa)", 1e-6))):
            ax = axes[row][col]
            sc = ax.scatter([r["x"][i] * 1e3 for i in mid], [r["z"][i] * 1e3 for i in mid],
                            c=[r[name][i] * scale for i in mid], s=60, marker="s", cmap="coolwarm")
            fig.colorbar(sc, ax=ax, label=label)
            ax.set_aspect("equal")
            ax.set_title("%s%s\n%s" % (stab, " C=%s" % coeff if stab.startswith("Littlewood") else "", label), fontsize=9)
            ax.set_xlabel("x (mm)")
        axes[0][col].set_ylabel("z (mm)")
        axes[1][col].set_ylabel("z (mm)")
    fig.suptitle("Correspondence column in compression (plane y = 4.5 mm, t = 20 us)")
    fig.tight_layout()
    os.makedirs(os.path.dirname(png), exist_ok=True)
    fig.savefig(png, dpi=110)
    print("wrote", png)


if __name__ == "__main__":
    main()
