#!/usr/bin/python3
"""Taylor bar impact: a 42CrMo4 cylinder hits a rigid frictionless wall at 287 m/s
(../../../shared/REFERENCE.md). One command writes the point cloud and the deck, runs kerf and
reduces the last Exodus record to the final length and impact-face diameter.

  /usr/bin/python3 taylor_bar.py --variant coarse|medium|fine [--material NAME] [--run] [--plot-only]
                                 [--stabilization NAME] [--kerf build/kerf] [--np 1] [--out DIR]

  (no --run)     write DIR/taylor_bar.yaml and DIR/taylor_bar.txt only
  --run          write them, run kerf in DIR, post-process
  --plot-only    post-process DIR/taylor_bar.e again (no writing, no run)

DIR is results/<tag>, tag = <variant>, with _<material> and _<stabilization> appended when
they are not the defaults. Post-processing writes results/<tag>.csv (one row per output record),
results/<tag>_history.png (length, face diameter and kinetic energy against time) and
results/<tag>_side.png (r against z, initial and final states).

The plots need Debian's python3-matplotlib, hence /usr/bin/python3. The Exodus file is read with
ncdump (no netCDF4 module needed).
"""
import argparse, csv, math, os, re, subprocess, sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from scene_tools import kerf_command, ncdump_vars, run_kerf, run_summary, yaml_value  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))

# ---- the scene (REFERENCE.md) -------------------------------------------------------------
L0 = 32.4e-3        # bar length (m)
R0 = 3.2e-3         # bar radius (m)
SPEED = 287.0       # impact speed (m/s), towards -z
T_END = 80e-6       # final time (s)
OUTPUT_EVERY = 1e-6  # target interval between output records (s)
E, NU, RHO = 206.9e9, 0.3, 7830.0
REF_LENGTH = (26.52e-3, 26.56e-3)     # reference FEM, final length (m)
REF_DIAMETER = (11.15e-3, 11.22e-3)   # reference FEM, impact-face diameter (m)

VARIANTS = {  # lattice spacing dx (m)
    "coarse": R0 / 4,   # 0.8 mm
    "medium": R0 / 6,   # 0.533 mm
    "fine": R0 / 8,     # 0.4 mm
}
# horizon = 2.015 dx: at 3.015 dx the nonlocal smoothing of the mushroom is wider (face diameter
# -9% at the medium spacing against -6% at 2.015 dx); 2.015 dx converges to the reference.
HORIZON_FACTOR = 2.015
SAFETY = 0.8             # Verlet safety factor
PENALTY_FACTOR = 10.0    # wall penalty stiffness = PENALTY_FACTOR * K / dx^2 (docs: "about 10 K / dx^2")
GAP_FACTOR = 1e-3        # the bar's impact face starts GAP_FACTOR * dx above the wall

# ---- materials: switching model is a change of dictionary ------------------------------------
# Every entry is written into the deck's material list as "name: value" after Material Model.
DEFAULT_MATERIAL = "Johnson Cook Correspondence"
MATERIALS = {
    # J2 perfect plasticity at the JC initial yield stress A: a comparison, not the reference model.
    "Elastic Plastic Correspondence": {
        "Density": RHO,
        "Young's Modulus": E,
        "Poisson's Ratio": NU,
        "Yield Stress": 806e6,
    },
    # The target model (Kerf's names, kerf --parameters "Johnson Cook Correspondence"; Initial
    # Temperature is left to its default, the reference temperature).
    # sigma_y = (A + B eps_p^n)(1 + C ln(epsdot/epsdot0))(1 - T*^m), T* = (T - Tr)/(Tm - Tr);
    # temperatures in kelvin (T0 = 20 C = 293.15 K, Tm = 1540 C = 1813.15 K; only differences
    # and the homologous temperature enter).
    "Johnson Cook Correspondence": {
        "Density": RHO,
        "Young's Modulus": E,
        "Poisson's Ratio": NU,
        "Yield Stress": 806e6,                # A
        "Hardening Constant": 614e6,          # B
        "Hardening Exponent": 0.168,          # n
        "Strain Rate Constant": 0.0089,       # C
        "Reference Strain Rate": 1.0,         # epsdot0 (1/s)
        "Thermal Softening Exponent": 1.1,    # m
        "Reference Temperature": 293.15,      # Tr = T0 (K)
        "Melting Temperature": 1813.15,       # Tm (K)
        "Specific Heat": 460.0,               # Cp (J/(kg K))
        "Taylor Quinney Coefficient": 0.9,    # fraction of plastic work turned into heat
    },
}


# Zero-energy-mode control of the correspondence models (docs: kerf --parameters "Elastic
# Plastic Correspondence"); "Automatic" writes nothing (Kerf's default, Wu Ren). Added to the
# material's entries, so it applies to any correspondence model above.
STABILIZATIONS = {
    "Automatic": {},
    "Wu Ren": {"Stabilization Type": "Wu Ren"},
    "Nonuniform Elastic": {"Stabilization Type": "Nonuniform Elastic"},
    "Littlewood Hourglass": {"Stabilization Type": "Littlewood Hourglass", "Hourglass Coefficient": 0.02},
    "None": {"Stabilization Type": "None"},
}


def slug(s):
    return re.sub(r"[^a-z0-9]+", "_", s.lower()).strip("_")


def bulk_modulus(params):
    return params["Young's Modulus"] / (3.0 * (1.0 - 2.0 * params["Poisson's Ratio"]))


def tag_of(variant, material, stabilization, coefficient=None):
    tag = variant
    if material != DEFAULT_MATERIAL:
        tag += "_" + slug(material)
    if stabilization != "Automatic":
        tag += "_" + slug(stabilization)
    if coefficient is not None:
        tag += "_c%g" % coefficient
    return tag


# ---- the point cloud --------------------------------------------------------------------------
def lattice(dx, gap):
    """Cell-centred cubic lattice: points at ((i+1/2)dx, (j+1/2)dx, gap + (k+1/2)dx), kept when
    the point (its cell's centre) lies inside the cylinder r <= R0, gap <= z <= gap + L0 (the
    PdQuickGrid convention: a cell belongs to the body when its centre does). Because the contact
    with the wall acts on a ball of half a cell around each point, the bar's face (not its first
    point layer) starts at z = gap. L0/dx and R0/dx need not be whole numbers: the lattice body
    is then a little longer or shorter than L0 (see measured_initial in the output)."""
    tol = 1e-9
    nr = int(math.ceil(R0 / dx)) + 1
    nz = int(math.floor(L0 / dx + 0.5 + tol))  # layers whose centre (k+1/2)dx <= L0
    c = (np.arange(-nr, nr) + 0.5) * dx
    X, Y = np.meshgrid(c, c, indexing="ij")
    keep = X ** 2 + Y ** 2 <= (R0 * (1 + tol)) ** 2
    xs, ys = X[keep], Y[keep]
    zs = gap + (np.arange(nz) + 0.5) * dx
    pts = np.array([(x, y, z) for z in zs for x, y in zip(xs, ys)])
    return pts, len(xs), nz


def write_mesh(path, pts, dx, per_layer, nz):
    vol = dx ** 3
    with open(path, "w") as f:
        f.write("# Taylor bar: cylinder R0 = %g m, L0 = %g m along z on a cubic lattice dx = %.6g m\n" % (R0, L0, dx))
        f.write("# %d points (%d per layer x %d layers); columns: x y z block volume\n" % (len(pts), per_layer, nz))
        for x, y, z in pts:
            f.write("%.9e %.9e %.9e 1 %.9e\n" % (x, y, z, vol))


# ---- the stable time step, as kerf estimates it (solvers/stable_time_step.cpp) ---------------
def stable_dt(dx, K, k_penalty):
    """Silling-Askari: dt = sqrt(2 rho / sum_j V_j c / |xi|), c = 18 K / (pi delta^4), smallest
    at an interior point (full neighbourhood); combined with the wall penalty,
    1/dt^2 = 1/dt_bonds^2 + 1/dt_pen^2, dt_pen = 2 sqrt(rho / k)."""
    delta = HORIZON_FACTOR * dx
    m = int(math.ceil(HORIZON_FACTOR))
    s = 0.0
    for i in range(-m, m + 1):
        for j in range(-m, m + 1):
            for k in range(-m, m + 1):
                r = math.sqrt(i * i + j * j + k * k) * dx
                if 0 < r <= delta:
                    s += 1.0 / r
    c = 18.0 * K / (math.pi * delta ** 4)
    dt_bonds = math.sqrt(2.0 * RHO / (dx ** 3 * c * s))
    dt_pen = 2.0 * math.sqrt(RHO / k_penalty)
    return 1.0 / math.sqrt(1.0 / dt_bonds ** 2 + 1.0 / dt_pen ** 2), dt_bonds, dt_pen


def output_frequency(dt):
    """Steps between records, about OUTPUT_EVERY; where possible one that divides the step count
    so that the last record falls on the final time (kerf writes only steps divisible by it)."""
    nsteps = int(math.floor(T_END / dt))
    target = max(1, int(round(OUTPUT_EVERY / dt)))
    for d in sorted(range(max(1, int(0.75 * target)), int(1.34 * target) + 2), key=lambda d: abs(d - target)):
        if nsteps % d == 0:
            return d, nsteps
    return target, nsteps


# ---- the deck ----------------------------------------------------------------------------------


def deck_text(variant, material, stabilization, dx, gap, k_penalty, freq, coefficient=None):
    params = dict(MATERIALS[material], **STABILIZATIONS[stabilization])
    if coefficient is not None:
        params["Stabilization Coefficient"] = coefficient
    mat = "".join("      %s: %s\n" % (k, yaml_value(v)) for k, v in params.items())
    return """\
# Taylor bar impact (generated by taylor_bar.py --variant {variant} --material "{material}"
#   --stabilization "{stabilization}"):
# 42CrMo4 cylinder R0 = {R0} m, L0 = {L0} m, axis along z, hitting a rigid frictionless wall
# (the half space z < 0) at {speed} m/s. Reference FEM (Johnson-Cook): final length 26.52-26.56 mm,
# impact-face diameter 11.15-11.22 mm.
Peridigm:
  Discretization:
    Type: "Text File"
    Input Mesh File: "taylor_bar.txt"
  Materials:
    Bar Material:
      Material Model: "{material}"
{mat}  Blocks:
    Bar:
      Block Names: "block_1"
      Material: "Bar Material"
      Horizon: {horizon}
  Rigid Bodies:
    Wall:
      Shape: "Half Space"
      Normal X: 0.0
      Normal Y: 0.0
      Normal Z: 1.0
      Position Z: "0.0"
      Penalty Stiffness: {kpen}
      Friction Coefficient: 0.0
  Boundary Conditions:
    Impact Velocity:
      Type: "Initial Velocity"
      Block: "block_1"
      Coordinate: "z"
      Value: "{vz}"
  Solver:
    Initial Time: 0.0
    Final Time: {tend}
    Verlet:
      Safety Factor: {safety}
  Output:
    Output Filename: "taylor_bar"
    Output Frequency: {freq}
    Output Variables:
      Displacement: true
      Velocity: true
      Global_Kinetic_Energy: true
""".format(variant=variant, material=material, stabilization=stabilization, R0=R0, L0=L0, speed=SPEED, mat=mat,
           horizon=repr(HORIZON_FACTOR * dx), kpen="%.6e" % k_penalty, vz=repr(-SPEED), tend=repr(T_END),
           safety=repr(SAFETY), freq=freq)


# ---- reading Exodus (scene_tools.ncdump_vars) -----------------------------------------------------


def read_exodus(path):
    header = subprocess.run(["ncdump", "-h", path], capture_output=True, text=True, check=True).stdout
    n = int(re.search(r"num_nodes = (\d+)", header).group(1))
    names = ncdump_vars(path, ["name_nod_var"])["name_nod_var"]
    idx = {nm.strip(): k + 1 for k, nm in enumerate(names)}  # 1-based, as vals_nod_var<k>
    want = ["DisplacementX", "DisplacementY", "DisplacementZ"]
    missing = [w for w in want if w not in idx]
    if missing:
        sys.exit("taylor_bar.py: %s has no %s (nodal variables: %s)" % (path, missing, names))
    separate = re.search(r"vals_nod_var1\(", header) is not None  # one netCDF variable per nodal variable
    vars_ = ["time_whole", "coordx", "coordy", "coordz"]
    vars_ += ["vals_nod_var%d" % idx[w] for w in want] if separate else ["vals_nod_var"]
    globals_ = []
    if "name_glo_var" in header:
        globals_ = [g.strip() for g in ncdump_vars(path, ["name_glo_var"])["name_glo_var"]]
        vars_.append("vals_glo_var")
    d = ncdump_vars(path, vars_)
    t = d["time_whole"]
    G = {}
    if globals_:
        gv = d["vals_glo_var"].reshape(len(t), len(globals_))
        G = {name: gv[:, k] for k, name in enumerate(globals_)}
    X = np.stack([d["coordx"], d["coordy"], d["coordz"]], axis=1)
    if separate:
        U = np.stack([d["vals_nod_var%d" % idx[w]].reshape(len(t), n) for w in want], axis=2)
    else:
        nv = len(names)
        allv = d["vals_nod_var"].reshape(len(t), nv, n)
        U = np.stack([allv[:, idx[w] - 1, :] for w in want], axis=2)
    return t, X, U, G


# ---- measures --------------------------------------------------------------------------------
def measure(Y, dx):
    """Final length and impact-face diameter of the deformed points Y (n x 3).

    Convention: each point stands for a cubic cell of width dx, so the bar's surface lies half a
    spacing beyond its outermost points; a point-to-point extent is therefore one dx short of the
    body's. length = (max z - min z) + dx; face diameter = 2 max r + dx over the points within
    dx of the lowest z (r the distance from the bar's axis x = y = 0; the scene is symmetric
    and frictionless, so the axis stays there). The raw extents (without the dx) are returned
    too."""
    z = Y[:, 2]
    zmin = z.min()
    raw_length = z.max() - zmin
    face = z <= zmin + dx
    r = np.hypot(Y[face, 0], Y[face, 1])
    raw_diameter = 2.0 * r.max()
    return raw_length + dx, raw_diameter + dx, raw_length, raw_diameter


def pct(value, band):
    """Percentage error against the middle of the reference band."""
    mid = 0.5 * (band[0] + band[1])
    return 100.0 * (value - mid) / mid


def postprocess(out, results, tag, dx, material, run_info=None):
    exo = os.path.join(out, "taylor_bar.e")
    if not os.path.exists(exo):
        sys.exit("taylor_bar.py: no %s (run with --run first)" % exo)
    t, X, U, G = read_exodus(exo)
    ke = G.get("Global_Kinetic_Energy", np.full(len(t), np.nan))
    rows = []
    for r in range(len(t)):
        L, D, Lraw, Draw = measure(X + U[r], dx)
        rows.append(dict(time=t[r], length=L, face_diameter=D, raw_length=Lraw, raw_face_diameter=Draw,
                         kinetic_energy=ke[r]))
    csv_path = os.path.join(results, tag + ".csv")
    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time_s", "length_m", "face_diameter_m", "raw_length_m", "raw_face_diameter_m", "kinetic_energy_J"])
        for row in rows:
            w.writerow(["%.6e" % row[k] for k in ("time", "length", "face_diameter", "raw_length", "raw_face_diameter",
                                                   "kinetic_energy")])
    first, last = rows[0], rows[-1]
    print("Taylor bar, %s (dx = %.4g mm), material %s" % (tag, dx * 1e3, material))
    if run_info:
        print("  run: %s" % run_info)
    print("  last record: t = %.4g us (%d records)" % (last["time"] * 1e6, len(rows)))
    print("  initial lattice body (t = 0, same convention): length %.3f mm (L0 %.2f), diameter %.3f mm (2 R0 %.2f)"
          % (first["length"] * 1e3, L0 * 1e3, first["face_diameter"] * 1e3, 2 * R0 * 1e3))
    print("  %-22s %10s %10s %16s %9s" % ("", "Kerf", "raw", "reference", "error"))
    for name, key, band in (("final length (mm)", "length", REF_LENGTH),
                            ("face diameter (mm)", "face_diameter", REF_DIAMETER)):
        print("  %-22s %10.3f %10.3f %8.2f-%-7.2f %+8.1f%%" % (name, last[key] * 1e3, last["raw_" + key] * 1e3,
                                                              band[0] * 1e3, band[1] * 1e3, pct(last[key], band)))
    print("  (Kerf = extent of the points + dx, raw = extent of the points; error against the middle of the band)")
    # A sound run loses kinetic energy to plastic work and keeps only the rebound's: energy that
    # grows again after its minimum by more than 5% of the initial comes from an instability.
    if np.all(np.isfinite(ke)) and ke[0] > 0:
        k_min = int(np.argmin(ke))
        print("  kinetic energy: %.1f J at t = 0, %.2f J at its minimum (t = %.3g us), %.2f J at the end"
              % (ke[0], ke[k_min], t[k_min] * 1e6, ke[-1]))
        if ke[k_min:].max() - ke[k_min] > 0.05 * ke[0]:
            k_max = k_min + int(np.argmax(ke[k_min:]))
            print("  WARNING: the kinetic energy grows again after its minimum (to %.1f J at t = %.3g us): the run is "
                  "unstable and its final shape is not to be trusted" % (ke[k_max], t[k_max] * 1e6))
    print("  wrote %s" % csv_path)
    plot(rows, X + U[-1], X, dx, results, tag, material)
    return rows


def plot(rows, Y, X, dx, results, tag, material):
    try:
        import matplotlib
    except ImportError:
        print("taylor_bar.py: no python3-matplotlib (Debian's, for /usr/bin/python3): no PNGs written")
        return
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    t = [r["time"] * 1e6 for r in rows]
    fig, axs = plt.subplots(3, 1, figsize=(6.4, 8.0), sharex=True, gridspec_kw=dict(height_ratios=[3, 3, 1.6]))
    for ax, key, band, label in ((axs[0], "length", REF_LENGTH, "length (mm)"),
                                 (axs[1], "face_diameter", REF_DIAMETER, "impact-face diameter (mm)")):
        ax.plot(t, [r[key] * 1e3 for r in rows], "-", label="Kerf (points + dx)")
        ax.plot(t, [r["raw_" + key] * 1e3 for r in rows], ":", lw=0.9, label="raw point extent")
        ax.axhspan(band[0] * 1e3, band[1] * 1e3, color="0.75", alpha=0.6, label="reference FEM, final")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axs[2].semilogy(t, [max(r["kinetic_energy"], 1e-3) for r in rows], "k-", lw=0.9)
    axs[2].set_ylabel("kinetic energy (J)")
    axs[2].grid(alpha=0.3)
    axs[2].set_xlabel("time (us)")
    axs[0].set_title("Taylor bar, %s (dx = %.3g mm)\n%s" % (tag, dx * 1e3, material), fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(results, tag + "_history.png"), dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(5.2, 6.4))
    ax.scatter(np.hypot(X[:, 0], X[:, 1]) * 1e3, X[:, 2] * 1e3, s=3, c="0.8", label="initial")
    ax.scatter(np.hypot(Y[:, 0], Y[:, 1]) * 1e3, Y[:, 2] * 1e3, s=4, c="C0", label="final (t = %.3g us)" % t[-1])
    ax.axhspan(REF_LENGTH[0] * 1e3, REF_LENGTH[1] * 1e3, color="C3", alpha=0.3, label="reference final length")
    ax.axvspan(REF_DIAMETER[0] * 0.5e3, REF_DIAMETER[1] * 0.5e3, color="C2", alpha=0.3,
               label="reference face radius")
    ax.axhline(0, color="k", lw=1.5)
    ax.set_xlabel("r (mm)")
    ax.set_ylabel("z (mm)")
    ax.set_aspect("equal")
    ax.set_xlim(0, max(1.15 * np.hypot(Y[:, 0], Y[:, 1]).max() * 1e3, REF_DIAMETER[1] * 0.5e3 + 3 * dx * 1e3))
    ax.set_title("Taylor bar side view, %s\n%s" % (tag, material), fontsize=8)
    ax.legend(fontsize=7, loc="center right")
    fig.tight_layout()
    fig.savefig(os.path.join(results, tag + "_side.png"), dpi=110)
    plt.close(fig)
    print("  wrote %s, %s" % (os.path.join(results, tag + "_history.png"), os.path.join(results, tag + "_side.png")))


# ---- main --------------------------------------------------------------------------------------
def main():
    a = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    a.add_argument("--variant", default="coarse", choices=list(VARIANTS))
    a.add_argument("--material", default=DEFAULT_MATERIAL, choices=list(MATERIALS))
    a.add_argument("--stabilization", default="Automatic", choices=list(STABILIZATIONS),
                   help="zero-energy-mode control of the correspondence model (default: Kerf's, Wu Ren)")
    a.add_argument("--coefficient", type=float, default=None,
                   help="Stabilization Coefficient of Wu Ren / Nonuniform Elastic (default: the material's)")
    a.add_argument("--horizon-factor", type=float, default=None, help="horizon / dx (default %g)" % HORIZON_FACTOR)
    a.add_argument("--run", action="store_true", help="run kerf and post-process")
    a.add_argument("--check", nargs=2, type=float, metavar=("LENGTH_TOL", "DIAMETER_TOL"),
                   help="with --run: exit 1 unless the final length and face diameter are within these fractions of "
                        "the reference and the run stayed stable (the regression test)")
    a.add_argument("--plot-only", action="store_true", help="post-process an earlier run again")
    a.add_argument("--kerf", default=os.path.join(HERE, "..", "..", "build", "kerf"))
    a.add_argument("--np", type=int, default=1, help="MPI ranks (the shared 2-core machine: keep 1)")
    a.add_argument("--out", default=None, help="run folder (default results/<variant>[_<material>])")
    args = a.parse_args()
    if args.horizon_factor:
        globals()["HORIZON_FACTOR"] = args.horizon_factor

    dx = VARIANTS[args.variant]
    tag = tag_of(args.variant, args.material, args.stabilization, args.coefficient)
    if args.horizon_factor:
        tag += "_h%g" % args.horizon_factor
    results = os.path.join(HERE, "results")
    out = args.out or os.path.join(results, tag)
    if args.out:  # a run elsewhere (the regression test) keeps its CSV and PNGs there too
        results = os.path.abspath(out)
    os.makedirs(out, exist_ok=True)
    label = args.material + ("" if args.stabilization == "Automatic" else ", " + args.stabilization)
    if args.plot_only:
        postprocess(out, results, tag, dx, label)
        return

    gap = GAP_FACTOR * dx
    K = bulk_modulus(MATERIALS[args.material])
    k_penalty = PENALTY_FACTOR * K / dx ** 2
    dt, dt_bonds, dt_pen = stable_dt(dx, K, k_penalty)
    dt *= SAFETY
    freq, nsteps = output_frequency(dt)
    pts, per_layer, nz = lattice(dx, gap)
    write_mesh(os.path.join(out, "taylor_bar.txt"), pts, dx, per_layer, nz)
    with open(os.path.join(out, "taylor_bar.yaml"), "w") as f:
        f.write(deck_text(args.variant, args.material, args.stabilization, dx, gap, k_penalty, freq, args.coefficient))
    print("wrote %s/taylor_bar.{yaml,txt}: %d points (%d per layer x %d layers), dx = %.4g mm, horizon %.4g mm"
          % (out, len(pts), per_layer, nz, dx * 1e3, HORIZON_FACTOR * dx * 1e3))
    print("expected dt = %.4g s (bonds %.4g, wall penalty %.4g, x %.2g): %d steps, a record every %d steps (%.3g us)"
          % (dt, dt_bonds, dt_pen, SAFETY, nsteps, freq, freq * dt * 1e6))
    if not args.run:
        return

    cmd = kerf_command(args.kerf, "taylor_bar.yaml", args.np)
    returncode, wall, logtext = run_kerf(cmd, out)
    if returncode != 0:
        sys.exit("kerf failed (exit %d); the end of %s/kerf.log:\n%s" % (returncode, out, logtext[-3000:]))
    info = run_summary(logtext, wall, dt)
    rows = postprocess(out, results, tag, dx, label, info)
    if args.check:
        check(rows, *args.check)


def check(rows, length_tol, diameter_tol):
    """The regression test's verdict: final length and face diameter within the given fractions of
    the reference band's middle, and no kinetic energy regained after its minimum (stability)."""
    last = rows[-1]
    errors = {"length": abs(pct(last["length"], REF_LENGTH)) / 100, "diameter": abs(pct(last["face_diameter"], REF_DIAMETER)) / 100}
    ke = np.array([r["kinetic_energy"] for r in rows])
    k_min = int(np.argmin(ke))
    stable = bool(np.all(np.isfinite(ke))) and ke[k_min:].max() - ke[k_min] <= 0.05 * ke[0]
    ok = errors["length"] <= length_tol and errors["diameter"] <= diameter_tol and stable
    print("check: length error %.1f%% (limit %.1f%%), diameter error %.1f%% (limit %.1f%%), %s: %s" % (
        100 * errors["length"], 100 * length_tol, 100 * errors["diameter"], 100 * diameter_tol,
        "stable" if stable else "UNSTABLE", "ok" if ok else "FAILED"))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
