#!/usr/bin/python3
"""Orthogonal cutting of Ti6Al4V, dry (Klippel et al. 2024; ../../../shared/REFERENCE.md), or of
AISI 4340 steel: a rigid wedge tool moves along -x through a plane-strain slab at an uncut chip
thickness h. One command writes the point cloud and the deck, runs kerf and reduces the tool's
reaction history to the cutting force Fc and the thrust force Ff per unit width of cut.

  /usr/bin/python3 cutting.py --variant coarse|fine|xfine --h 0.10 --run [--material ti6al4v|aisi4340]
                              [--speed 20] [--rake 0] [--clearance 7] [--edge-radius 0.035]
                              [--friction 0.35] [--cut-length 8] [--damage johnson-cook|none]
                              [--critical-damage 1] [--fracture-energy G_F] [--contact] [--plot-only]
                              [--check FC_TOL] [--check-chip continuous|segmented] [--np 1]
                              [--kerf ../../build/kerf] [--out DIR]

  (no --run)     write DIR/cutting.yaml, DIR/cutting.txt (points), DIR/cutting_fixed.txt (node set)
  --run          write them, run kerf in DIR, post-process
  --plot-only    post-process DIR/cutting_Tool.csv and DIR/cutting.e again

DIR is results/<tag>; tag = <variant>_h<h in mm> with _<material>, _v<speed>, _rake<deg>, ..., _dc<D>, _contact
appended for options that are not the defaults (README.md). Post-processing writes
results/<tag>.csv (the force history per unit width), results/<tag>_forces.png (Fc, Ff against
tool travel, measurement as lines) and results/<tag>_chip.png (the deformed points of the last record, x-y view, coloured by equivalent
plastic strain and temperature).

The plots need Debian's python3-matplotlib, hence /usr/bin/python3. The Exodus file is read with
ncdump (no netCDF4 module needed). Structure and conventions follow ../taylor_bar/taylor_bar.py.
"""
import argparse, csv, math, os, re, subprocess, sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from scene_tools import kerf_command, ncdump_vars, run_kerf, run_summary, yaml_value  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))

# ---- the measurement (REFERENCE.md: Klippel et al., Int J Adv Manuf Technol 135 (2024) 2871) ----
# Dry orthogonal cutting of Ti6Al4V at 70 m/min, edge radius 33-42 um; forces in N per mm of
# width of cut (the table gives N; a width of 1 mm is assumed, "not checked" in REFERENCE.md).
MEASURED = {0.04: (100.0, 104.0), 0.10: (203.0, 135.0), 0.20: (334.0, 179.0)}  # h (mm): (Fc, Ff) N/mm
REFERENCE_MARGIN = 0.25   # REFERENCE.md: "use with a 25% margin"
REAL_SPEED = 70.0 / 60.0  # m/s, the experiment's cutting speed


def measured(h_mm):
    """(Fc, Ff) in N/mm at h (mm): the table where it has h, else its linear fit."""
    for hk, v in MEASURED.items():
        if abs(h_mm - hk) < 1e-9:
            return v
    return 51.0 + 1461.0 * h_mm, 88.0 + 465.0 * h_mm


# ---- the workpiece materials (REFERENCE.md), Johnson-Cook flow and failure ----------------------------
# Ti6Al4V (Klippel 2026), the measured case. Assumptions (not in the reference): E 113.8 GPa,
# nu 0.342, rho 4430 kg/m^3, Cp 526 J/(kg K), Taylor-Quinney 0.9, reference strain rate 1/s.
# AISI 4340 steel (REFERENCE.md's flow stress and D1..D5), no measurement here: the chip form
# only. Assumptions: E 205 GPa, nu 0.29, rho 7850 kg/m^3, Cp 475 J/(kg K), Taylor-Quinney 0.9,
# T0 300 K, friction as Ti6Al4V's. Temperatures in K.
# Fracture energy of the damage evolution (Kerf's `Fracture Energy`; docs/correspondence.md): in
# neither reference, so taken from the plane-strain fracture toughness, G_f = (1 - nu^2) K_IC^2 / E:
# K_IC = 55 MPa m^0.5 for Ti6Al4V, the low end of the 55-75 MPa m^0.5 recalled for the annealed
# alloy (README.md, "Fracture energy", has the forces over that range), and 60 MPa m^0.5 for
# AISI 4340, a value recalled for the quenched and tempered steel (not checked).
WORKPIECES = {
    "ti6al4v": dict(
        name="Ti6Al4V", E=113.8e9, nu=0.342, rho=4430.0, toughness=55.0e6, friction=0.35,
        flow={"Yield Stress": 852.1e6,              # A
              "Hardening Constant": 338.9e6,        # B
              "Hardening Exponent": 0.148,          # n
              "Strain Rate Constant": 0.02754,      # C
              "Reference Strain Rate": 1.0,         # epsdot0 (1/s), assumed
              "Thermal Softening Exponent": 0.5961,  # m
              "Reference Temperature": 300.0,       # T0 (K); also the initial temperature (Kerf's default)
              "Melting Temperature": 1836.0,        # Tm (K)
              "Specific Heat": 526.0,               # Cp (J/(kg K)), assumed
              "Taylor Quinney Coefficient": 0.9},   # assumed
        failure=(-0.09, 0.25, -0.5, 0.014, 3.87)),  # D1..D5
    "aisi4340": dict(
        name="AISI4340", E=205.0e9, nu=0.29, rho=7850.0, toughness=60.0e6, friction=0.35,
        flow={"Yield Stress": 792.0e6, "Hardening Constant": 510.0e6, "Hardening Exponent": 0.26,
              "Strain Rate Constant": 0.014, "Reference Strain Rate": 1.0, "Thermal Softening Exponent": 1.03,
              "Reference Temperature": 300.0, "Melting Temperature": 1793.0, "Specific Heat": 475.0,
              "Taylor Quinney Coefficient": 0.9},
        failure=(0.05, 3.44, -2.12, 0.002, 0.61)),
}
DEFAULT_WORKPIECE = "ti6al4v"


def material_block(w):
    """The deck's material parameters of workpiece w ("Stabilization Type" left out: Kerf's default,
    Automatic = Wu Ren)."""
    return dict([("Material Model", "Johnson Cook Correspondence"), ("Density", w["rho"]), ("Young's Modulus", w["E"]),
                 ("Poisson's Ratio", w["nu"])] + list(w["flow"].items()))


def damage_block(w):
    """The Johnson-Cook failure strain of workpiece w, its D1..D5 at the flow stress' reference rate
    and temperatures."""
    d = {"Damage Model": "Johnson Cook"}
    d.update(("D%d" % (k + 1), v) for k, v in enumerate(w["failure"]))
    d.update({"Reference Strain Rate": w["flow"]["Reference Strain Rate"],
              "Reference Temperature": w["flow"]["Reference Temperature"],
              "Melting Temperature": w["flow"]["Melting Temperature"]})
    return d


def fracture_energy(w):
    """The workpiece's default G_f, rounded to 100 J/m^2 as the decks write it."""
    return round((1.0 - w["nu"] ** 2) * w["toughness"] ** 2 / w["E"], -2)  # Ti6Al4V: 23,500 J/m^2, AISI 4340: 16,100


# ---- the scene, in units of the uncut chip thickness h ---------------------------------------------
VARIANTS = {"coarse": 4, "fine": 8, "xfine": 16}  # points per h: dx = h / N
HORIZON_FACTOR = 2.015   # horizon / dx (what the Taylor bar found best)
LAYERS = 3               # points through the slab thickness (z); plane strain: u_z = 0 everywhere
WORK_HEIGHT = 4.0        # workpiece height / h (3 h of material below the cut)
MARGIN = 3.0             # workpiece left of the end of the cut / h
FIXED_ROWS = 2           # bottom rows and left columns held (u_x = u_y = 0)
TOOL_HEIGHT = 10.0       # wedge height above its tip / h (room for the chip to climb the rake face)
TOOL_LENGTH = 3.0        # wedge length behind the tip / h (the clearance face)
GAP_FACTOR = 0.1         # the tool starts this many dx clear of the workpiece's right face
SAFETY = 0.8             # Verlet safety factor (as the Taylor bar)
PENALTY_FACTOR = 10.0    # tool penalty = PENALTY_FACTOR K / dx^2 (docs: "about 10 K / dx^2")
RECORDS = 20             # Exodus records (the chip snapshots) over the run
FORCE_SAMPLES = 500      # rows of the tool CSV over the run (the tool's Output Frequency)
STEADY_FROM = 0.5        # the steady part: tool travel from this fraction of the cut length on

DEFAULTS = dict(speed=20.0, rake=0.0, clearance=7.0, edge_radius=0.035, cut_length=8.0, damage="johnson-cook",
                critical_damage=1.0, contact=False)  # friction and fracture energy: the workpiece's
CONTACT_RADIUS = 0.9     # --contact: Short Range Force radius / dx (pairs of failed points touch below it)
CONTACT_SEARCH = 1.5     # --contact: search radius / dx


def bulk_modulus(w):
    return w["E"] / (3.0 * (1.0 - 2.0 * w["nu"]))


def workpiece_defaults(a):
    """The friction and fracture energy a run uses: the options' where given, else the workpiece's."""
    w = WORKPIECES[a.material]
    friction = w["friction"] if a.friction is None else a.friction
    gf = fracture_energy(w) if a.fracture_energy is None else a.fracture_energy
    return w, friction, gf


def tag_of(variant, h_mm, a):
    w, friction, gf = workpiece_defaults(a)
    tag = "%s_h%.2f" % (variant, h_mm)
    if a.material != DEFAULT_WORKPIECE:
        tag += "_" + a.material
    for value, default, fmt in ((a.speed, DEFAULTS["speed"], "_v%g"), (a.rake, DEFAULTS["rake"], "_rake%g"),
                                (a.clearance, DEFAULTS["clearance"], "_clear%g"),
                                (a.edge_radius, DEFAULTS["edge_radius"], "_r%g"), (friction, w["friction"], "_mu%g"),
                                (a.cut_length, DEFAULTS["cut_length"], "_cut%g")):
        if value != default:
            tag += fmt % value
    if a.damage != DEFAULTS["damage"]:
        tag += "_" + a.damage.replace("-", "_")
    if a.critical_damage != DEFAULTS["critical_damage"]:
        tag += "_dc%g" % a.critical_damage
    if a.damage == "johnson-cook" and gf != fracture_energy(w):
        tag += "_gf%g" % (gf / 1e3)
    if a.contact:
        tag += "_contact"
    return tag


# ---- the tool's shape, as contact/tool_shapes.hpp builds it -----------------------------------------
def wedge_polygon(rake, clearance, height, length):
    """The sharp wedge in (u, v) = (x - x_tip, y - y_tip): tip at the origin, rake face rising from
    it leaning back by the rake angle, clearance face running back (+u) rising by the clearance
    angle (tool_shapes.hpp, wedge_profile). Angles in radians."""
    return [(0.0, 0.0), (length, length * math.tan(clearance)), (length, height), (height * math.tan(rake), height)]


def rounded_inner(poly, radius):
    """Profile::convex: each edge moved inward by the radius, the new vertices where neighbouring
    moved edges meet; the rounded tool is this polygon grown by the radius."""
    if radius == 0:
        return list(poly)
    n = len(poly)
    lines = []
    for k in range(n):
        (ax, ay), (bx, by) = poly[k], poly[(k + 1) % n]
        l = math.hypot(bx - ax, by - ay)
        nx, ny = -(by - ay) / l, (bx - ax) / l
        lines.append((nx, ny, nx * ax + ny * ay + radius))
    out = []
    for k in range(n):
        a1, b1, c1 = lines[(k - 1) % n]
        a2, b2, c2 = lines[k]
        det = a1 * b2 - b1 * a2
        out.append(((c1 * b2 - b1 * c2) / det, (a1 * c2 - c1 * a2) / det))
    return out


def tool_outline(poly, radius, n_arc=24):
    """Closed outline of the rounded tool (for the plots): the inner polygon's edges pushed out by
    the radius, joined by arcs."""
    inner = rounded_inner(poly, radius)
    if radius == 0:
        return np.array(inner + [inner[0]])
    n = len(inner)
    pts = []
    for k in range(n):
        (px, py), (cx, cy), (nx_, ny_) = inner[(k - 1) % n], inner[k], inner[(k + 1) % n]
        a_in = math.atan2(-(cx - px), cy - py)     # outward normal of the edge before (CCW: (dy, -dx))
        a_out = math.atan2(-(nx_ - cx), ny_ - cy)  # outward normal of the edge after
        while a_out < a_in:
            a_out += 2 * math.pi
        for s in np.linspace(a_in, a_out, n_arc):
            pts.append((cx + radius * math.cos(s), cy + radius * math.sin(s)))
    pts.append(pts[0])
    return np.array(pts)


# ---- the point cloud ---------------------------------------------------------------------------------
def lattice(dx, nx, ny, nz):
    """Cell-centred cubic lattice ((i+1/2)dx, (j+1/2)dx, (k+1/2)dx): the workpiece occupies
    [0, nx dx] x [0, ny dx] x [0, nz dx]; its top surface (where the tool's half-cell contact balls
    meet the tool) is y = ny dx."""
    i, j, k = np.meshgrid(np.arange(nx), np.arange(ny), np.arange(nz), indexing="ij")
    return np.stack([(i.ravel() + 0.5) * dx, (j.ravel() + 0.5) * dx, (k.ravel() + 0.5) * dx], axis=1)


def write_mesh(path, pts, dx, nx, ny, nz):
    with open(path, "w") as f:
        f.write("# Orthogonal cutting workpiece: plane-strain slab on a cubic lattice dx = %.6g m\n" % dx)
        f.write("# %d points (%d x %d x %d); columns: x y z block volume\n" % (len(pts), nx, ny, nz))
        for x, y, z in pts:
            f.write("%.9e %.9e %.9e 1 %.9e\n" % (x, y, z, dx ** 3))


def write_node_set(path, ids, what):
    with open(path, "w") as f:
        f.write("# %s: %d point ids (1-based, the order of cutting.txt)\n" % (what, len(ids)))
        for i in ids:
            f.write("%d\n" % i)


# ---- the stable time step, as kerf estimates it (solvers/stable_time_step.cpp) -------------------------
def stable_dt(dx, K, rho, k_penalty, nz):
    """Silling-Askari dt = sqrt(2 rho / sum_j V_j c / |xi|), c = 18 K / (pi delta^4), at the point
    with the fullest neighbourhood (a point inside the slab's middle layer: the slab is only nz
    layers thick), combined with the tool penalty, 1/dt^2 = 1/dt_bonds^2 + 1/dt_pen^2,
    dt_pen = 2 sqrt(rho / k)."""
    delta = HORIZON_FACTOR * dx
    m = int(math.ceil(HORIZON_FACTOR))
    best = 0.0
    for layer in range(nz):
        s = 0.0
        for i in range(-m, m + 1):
            for j in range(-m, m + 1):
                for k in range(-m, m + 1):
                    if not 0 <= layer + k < nz:
                        continue
                    r = math.sqrt(i * i + j * j + k * k) * dx
                    if 0 < r <= delta:
                        s += 1.0 / r
        best = max(best, s)
    c = 18.0 * K / (math.pi * delta ** 4)
    dt_bonds = math.sqrt(2.0 * rho / (dx ** 3 * c * best))
    dt_pen = 2.0 * math.sqrt(rho / k_penalty)
    return 1.0 / math.sqrt(1.0 / dt_bonds ** 2 + 1.0 / dt_pen ** 2), dt_bonds, dt_pen


# ---- the deck ------------------------------------------------------------------------------------------


def deck_text(s):
    w = s["workpiece"]
    mat = "".join("      %s: %s\n" % (k, yaml_value(v)) for k, v in material_block(w).items())
    if s["damage"] == "johnson-cook":
        d = damage_block(w)
        if s["critical_damage"] != 1.0:
            d["Critical Damage"] = s["critical_damage"]
        if s["fracture_energy"] > 0.0:
            d["Fracture Energy"] = s["fracture_energy"]
        dmg = "  Damage Models:\n    Ductile:\n" + "".join("      %s: %s\n" % (k, yaml_value(v)) for k, v in d.items())
        dmg_line = '      Damage Model: "Ductile"\n'
        dmg_out = "      Ductile_Damage: true\n"
    else:
        dmg, dmg_line, dmg_out = "", "", ""
    contact = ""
    if s["contact"]:
        # Points whose bonds broke (failed points, Broken Bonds: Touch) or that were never bonded
        # repel once closer than the contact radius (a broken pair: than its reference distance).
        contact = """\
  Contact:
    Search Radius: {search!r}
    Broken Bonds: "Touch"
    Models:
      Fragments:
        Contact Model: "Short Range Force"
        Contact Radius: {radius!r}
        Spring Constant: {k!r}
        Friction Coefficient: {mu!r}
    Interactions:
      Self Contact:
        Contact Model: "Fragments"
""".format(search=CONTACT_SEARCH * s["dx"], radius=CONTACT_RADIUS * s["dx"], k=bulk_modulus(w), mu=s["friction"])
    return """\
# Orthogonal cutting of {name} (generated by cutting.py {argv}).
# Plane-strain slab {lx:.4g} x {ly:.4g} x {lz:.4g} mm (x cutting direction, y up, z thickness), dx = {dx_um:.4g} um;
# a rigid wedge (rake {rake:g} deg, clearance {clear:g} deg, edge radius {r_um:g} um, friction {mu:g}) moves along -x
# at {speed:g} m/s with its lowest point h = {h_mm:g} mm below the top surface, over a cut of {cut_mm:.4g} mm.
# {measured}
Peridigm:
  Discretization:
    Type: "Text File"
    Input Mesh File: "cutting.txt"
  Materials:
    {name}:
{mat}{dmg}  Blocks:
    Workpiece:
      Block Names: "block_1"
      Material: "{name}"
{dmg_line}      Horizon: {horizon}
{contact}  Rigid Bodies:
    Tool:
      Shape: "Wedge"
      Axis X: 0.0
      Axis Y: 0.0
      Axis Z: 1.0
      Cutting Direction X: -1.0
      Cutting Direction Y: 0.0
      Cutting Direction Z: 0.0
      Rake Angle: {rake!r}
      Clearance Angle: {clear!r}
      Edge Radius: {radius!r}
      Height: {height!r}
      Length: {length!r}
      Position X: "{x0!r} - {speed!r}*t"
      Position Y: "{y0!r}"
      Position Z: "0.0"
      Penalty Stiffness: {kpen}
      Friction Coefficient: {mu!r}
      Output Frequency: {ffreq}
  Boundary Conditions:
    Fixed Node Set: "cutting_fixed.txt"
    Plane Strain:
      Type: "Prescribed Displacement"
      Block: "block_1"
      Coordinate: "z"
      Value: "0.0"
    Fixed X:
      Type: "Prescribed Displacement"
      Node Set: "Fixed Node Set"
      Coordinate: "x"
      Value: "0.0"
    Fixed Y:
      Type: "Prescribed Displacement"
      Node Set: "Fixed Node Set"
      Coordinate: "y"
      Value: "0.0"
  Solver:
    Initial Time: 0.0
    Final Time: {tend!r}
    Verlet:
      Safety Factor: {safety!r}
  Output:
    Output Filename: "cutting"
    Output Frequency: {freq}
    Output Variables:
      Displacement: true
      Velocity: true
      Equivalent_Plastic_Strain: true
      Temperature: true
      Von_Mises_Stress: true
      Damage: true
{dmg_out}      Global_Kinetic_Energy: true
""".format(argv=" ".join(sys.argv[1:]), lx=s["lx"] * 1e3, ly=s["ly"] * 1e3, lz=s["lz"] * 1e3, dx_um=s["dx"] * 1e6,
           rake=s["rake"], clear=s["clearance"], r_um=s["edge_radius"] * 1e6, radius=s["edge_radius"], mu=s["friction"],
           speed=s["speed"], h_mm=s["h"] * 1e3, cut_mm=s["cut"] * 1e3, name=w["name"],
           measured=("Measured (Klippel et al. 2024, 70 m/min): Fc = %g N/mm, Ff = %g N/mm." % s["measured"]
                     if s["measured"] else "No measurement for this workpiece here."),
           mat=mat, dmg=dmg, dmg_line=dmg_line, dmg_out=dmg_out, contact=contact, horizon=repr(HORIZON_FACTOR * s["dx"]),
           height=s["tool_height"], length=s["tool_length"], x0=s["x0"], y0=s["y0"], kpen="%.6e" % s["kpen"],
           tend=s["tend"], safety=SAFETY, freq=s["freq"], ffreq=s["ffreq"])


# ---- reading Exodus (scene_tools.ncdump_vars) ---------------------------------------------------------


def read_last_record(path):
    """Reference coordinates, and the last record's time, displacement, velocity and element
    variables ({name: values per point}) of a Kerf Exodus file (one block of sphere elements,
    element k = node k)."""
    header = subprocess.run(["ncdump", "-h", path], capture_output=True, text=True, check=True).stdout
    n = int(re.search(r"num_nodes = (\d+)", header).group(1))
    nodal = [s.strip() for s in ncdump_vars(path, ["name_nod_var"])["name_nod_var"]]
    elem = [s.strip() for s in ncdump_vars(path, ["name_elem_var"])["name_elem_var"]] if "name_elem_var" in header else []
    want_nod = [v for v in ("DisplacementX", "DisplacementY", "DisplacementZ", "VelocityX", "VelocityY", "VelocityZ")
                if v in nodal]
    separate = re.search(r"vals_nod_var1\(", header) is not None
    names = ["time_whole", "coordx", "coordy", "coordz"]
    names += ["vals_nod_var%d" % (nodal.index(v) + 1) for v in want_nod] if separate else ["vals_nod_var"]
    names += ["vals_elem_var%deb1" % (k + 1) for k in range(len(elem))]
    d = ncdump_vars(path, names)
    t = d["time_whole"]
    nt = len(t)
    X = np.stack([d["coordx"], d["coordy"], d["coordz"]], axis=1)
    nod = {}
    for v in want_nod:
        if separate:
            nod[v] = d["vals_nod_var%d" % (nodal.index(v) + 1)].reshape(nt, n)[-1]
        else:
            nod[v] = d["vals_nod_var"].reshape(nt, len(nodal), n)[-1, nodal.index(v)]
    el = {}
    for k, v in enumerate(elem):
        arr = d.get("vals_elem_var%deb1" % (k + 1))
        if arr is not None and arr.size == nt * n:
            el[v] = arr.reshape(nt, n)[-1]
    U = np.stack([nod["DisplacementX"], nod["DisplacementY"], nod["DisplacementZ"]], axis=1)
    V = np.stack([nod[c] for c in ("VelocityX", "VelocityY", "VelocityZ")], axis=1) if "VelocityX" in nod else None
    return t[-1], X, U, V, el


# ---- post-processing -------------------------------------------------------------------------------
def read_forces(path):
    rows = list(csv.DictReader(open(path)))
    F = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
    if "cutting" not in F:  # a CSV from before the wedge's named components (normal, rolling, side):
        F["cutting"], F["thrust"] = F["Fx"], F["Fy"]  # what they are for this set-up
    return F


def pct(value, ref):
    return 100.0 * (value - ref) / ref


def postprocess(out, results, tag, s, run_info=None):
    csv_in = os.path.join(out, "cutting_Tool.csv")
    if not os.path.exists(csv_in):
        sys.exit("cutting.py: no %s (run with --run first)" % csv_in)
    F = read_forces(csv_in)
    width_mm = s["lz"] * 1e3
    travel = s["speed"] * F["time"] - s["approach"]  # tool travel since it reached the workpiece (m)
    fc = F["cutting"] / width_mm  # the material pushes the tool back (+x) against its motion (-x): cutting force
    ff = F["thrust"] / width_mm   # and up (+y), away from the machined surface: thrust (feed) force
    fz = F["Fz"] / width_mm
    steady = (travel >= STEADY_FROM * s["cut"]) & (travel <= s["cut"] * (1 + 1e-9))
    if not steady.any():
        sys.exit("cutting.py: the force history does not reach the steady part (travel %.3g mm of %.3g mm)"
                 % (travel.max() * 1e3, s["cut"] * 1e3))
    fc_mean, ff_mean = fc[steady].mean(), ff[steady].mean()
    fc_std, ff_std = fc[steady].std(), ff[steady].std()
    fc_ref, ff_ref = s["measured"] or (float("nan"), float("nan"))  # nan: no measurement for this workpiece
    csv_path = os.path.join(results, tag + ".csv")
    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time_s", "travel_mm", "Fc_N_per_mm", "Ff_N_per_mm", "Fz_N_per_mm", "steady"])
        for k in range(len(travel)):
            w.writerow(["%.6e" % F["time"][k], "%.6f" % (travel[k] * 1e3), "%.4f" % fc[k], "%.4f" % ff[k],
                        "%.4g" % fz[k], int(steady[k])])
    print("Orthogonal cutting of %s, %s: h = %.3g mm, dx = %.4g um, width %.4g mm, %g m/s, rake %g, clearance %g, "
          "edge radius %g um, friction %g" % (s["workpiece"]["name"], tag, s["h"] * 1e3, s["dx"] * 1e6, width_mm, s["speed"], s["rake"],
                                              s["clearance"], s["edge_radius"] * 1e6, s["friction"]))
    if run_info:
        print("  run: %s" % run_info)
    # the whole cut was run when the history reaches its end (within two samples)
    spacing = float(np.median(np.diff(travel))) if len(travel) > 1 else 0.0
    end = min(travel.max(), s["cut"])
    whole = travel.max() >= s["cut"] - 2.0 * spacing
    print("  steady part: tool travel %.3g-%.3g mm (the second half of the cut%s), %d samples"
          % (STEADY_FROM * s["cut"] * 1e3, end * 1e3, "" if whole else
             ", CUT SHORT: the run stopped before the end of the cut", steady.sum()))
    def against(ref, value):  # the measured value and Kerf's error, or dashes where nothing was measured
        return "%12.0f %+8.1f%%" % (ref, pct(value, ref)) if np.isfinite(ref) else "%12s %9s" % ("-", "-")
    print("  %-24s %14s %12s %9s" % ("", "Kerf", "measured", "error"))
    print("  %-24s %7.1f +- %4.1f %s" % ("cutting force Fc (N/mm)", fc_mean, fc_std, against(fc_ref, fc_mean)))
    print("  %-24s %7.1f +- %4.1f %s" % ("thrust force Ff (N/mm)", ff_mean, ff_std, against(ff_ref, ff_mean)))
    print("  Ff/Fc %.2f%s; peak Fc %.1f N/mm at travel %.3f mm, peak Ff %.1f N/mm at %.3f mm; side force "
          "|Fz| max %.2g N/mm" % (ff_mean / fc_mean if fc_mean else float("nan"),
                                  " (measured %.2f)" % (ff_ref / fc_ref) if np.isfinite(fc_ref) else "", fc.max(),
                                  travel[np.argmax(fc)] * 1e3, ff.max(), travel[np.argmax(ff)] * 1e3, np.abs(fz).max()))
    print("  (+- is the standard deviation of the samples over the steady part; measured at %.3g m/s, run at %g m/s)"
          % (REAL_SPEED, s["speed"]))
    wavelength = dominant_wavelength(travel[steady], fc[steady])
    print("  Fc fluctuation over the steady part: std/mean %.2f, dominant wavelength %.3g mm of travel (%.2g h; a "
          "segmented chip's force oscillates with the segment pitch, about h)"
          % (fc_std / fc_mean if fc_mean else float("nan"), wavelength * 1e3, wavelength / s["h"]))
    print("  wrote %s" % csv_path)
    result = dict(fc=fc_mean, ff=ff_mean, fc_std=fc_std, ff_std=ff_std, fc_ref=fc_ref, ff_ref=ff_ref,
                  finite=bool(np.all(np.isfinite(fc)) and np.all(np.isfinite(ff))),
                  # The wedge's named columns for this set-up (cutting along -x, rake face up +y).
                  named=bool(np.allclose(F["cutting"], F["Fx"], rtol=1e-12, atol=0) and
                             np.allclose(F["thrust"], F["Fy"], rtol=1e-12, atol=0)),
                  complete=bool(whole), fc_period=wavelength)
    chip = chip_summary(out, s)
    result.update(chip)
    plot(results, tag, s, travel, fc, ff, steady, result, chip)
    return result


def dominant_wavelength(travel, force):
    """The travel period of the largest Fourier component of a force history (equally spaced samples,
    mean removed, Hann window); nan with fewer than 8 samples."""
    if len(force) < 8:
        return float("nan")
    y = (force - force.mean()) * np.hanning(len(force))
    power = np.abs(np.fft.rfft(y)) ** 2
    freqs = np.fft.rfftfreq(len(force), d=float(np.median(np.diff(travel))))
    k = 1 + int(np.argmax(power[1:]))
    return 1.0 / freqs[k]


def chip_summary(out, s):
    """The last record: deformed points, the chip (points above the original top surface), failed
    points and points that left the scene."""
    exo = os.path.join(out, "cutting.e")
    if not os.path.exists(exo):
        print("  no %s: no chip picture" % exo)
        return {}
    t, X, U, V, el = read_last_record(exo)
    Y = X + U
    top = s["ly"]
    chip = Y[:, 1] > top + 0.5 * s["dx"]
    D = el.get("Ductile_Damage")
    # Kerf caps D at the Critical Damage and fails the point there (damage/johnson_cook)
    failed = (D >= s["critical_damage"] * (1 - 1e-12)) if D is not None else np.zeros(len(Y), bool)
    bd = el.get("Damage")  # fraction of the point's bonds that are broken
    detached = (bd > 0.5) if bd is not None else failed
    box_lo = np.array([-2 * s["h"], -2 * s["h"]])
    box_hi = np.array([s["lx"] + 2 * s["tool_length"], top + s["tool_height"] + 2 * s["h"]])
    outside = np.any(Y[:, :2] < box_lo, axis=1) | np.any(Y[:, :2] > box_hi, axis=1)
    speed = np.linalg.norm(V, axis=1) if V is not None else np.zeros(len(Y))
    fast = speed > 5 * s["speed"]
    eqps = el.get("Equivalent_Plastic_Strain", np.zeros(len(Y)))
    T = el.get("Temperature", np.full(len(Y), np.nan))
    print("  last record t = %.4g us: chip %d points (above the top surface), highest %.3g mm above it; "
          "failed points %d (D = Critical Damage), with over half their bonds broken %d; outside the scene %d; "
          "faster than 5x the cutting speed %d (max %.3g m/s)"
          % (t * 1e6, chip.sum(), (Y[:, 1].max() - top) * 1e3, failed.sum(), detached.sum(), outside.sum(), fast.sum(),
             speed.max()))
    if chip.any():
        print("  chip points failed: %d of %d; with over half their bonds broken: %d" % ((failed & chip).sum(), chip.sum(),
                                                                                    (detached & chip).sum()))
    localization = float("nan")
    if chip.any():
        # Localization: in a segmented chip the strain sits in shear bands between nearly undeformed
        # segments, so its upper decile is many times its median; a continuous chip is sheared evenly.
        localization = np.percentile(eqps[chip], 90) / max(np.median(eqps[chip]), 1e-12)
        print("  chip: equivalent plastic strain median %.2f, 90th percentile %.2f (%.1f x the median), max %.2f; "
              "temperature median %.0f K, max %.0f K"
              % (np.median(eqps[chip]), np.percentile(eqps[chip], 90), localization, eqps[chip].max(),
                 np.nanmedian(T[chip]), np.nanmax(T[chip])))
    return dict(t_last=t, Y=Y, X=X, eqps=eqps, T=T, failed=failed, detached=detached, n_chip=int(chip.sum()),
                localization=float(localization),
                n_failed=int(failed.sum()), n_detached=int(detached.sum()),
                n_outside=int(outside.sum()), n_fast=int(fast.sum()), max_speed=float(speed.max()))


def plot(results, tag, s, travel, fc, ff, steady, r, chip):
    try:
        import matplotlib
    except ImportError:
        print("cutting.py: no python3-matplotlib (Debian's, for /usr/bin/python3): no PNGs written")
        return
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    title = ("%s orthogonal cutting, %s: h = %.3g mm, dx = %.3g um, %g m/s\nrake %g deg, clearance %g deg, "
             "edge radius %g um, friction %g" % (s["workpiece"]["name"], tag, s["h"] * 1e3, s["dx"] * 1e6, s["speed"], s["rake"], s["clearance"],
                                                 s["edge_radius"] * 1e6, s["friction"]))
    fig, ax = plt.subplots(figsize=(7.0, 4.6))
    mm = travel * 1e3
    ax.plot(mm, fc, "-", color="C0", lw=0.8, label="Fc (cutting), Kerf")
    ax.plot(mm, ff, "-", color="C1", lw=0.8, label="Ff (thrust), Kerf")
    x0, x1 = STEADY_FROM * s["cut"] * 1e3, s["cut"] * 1e3
    ax.hlines([r["fc"]], x0, x1, colors="C0", lw=2.2, label="Kerf steady mean Fc %.0f N/mm" % r["fc"])
    ax.hlines([r["ff"]], x0, x1, colors="C1", lw=2.2, label="Kerf steady mean Ff %.0f N/mm" % r["ff"])
    for val, c, name in ((r["fc_ref"], "C0", "Fc"), (r["ff_ref"], "C1", "Ff")):
        if not np.isfinite(val):
            continue
        ax.axhline(val, color=c, ls="--", lw=1.2, label="measured %s %.0f N/mm (70 m/min)" % (name, val))
        ax.axhspan(val * (1 - REFERENCE_MARGIN), val * (1 + REFERENCE_MARGIN), color=c, alpha=0.08)
    ax.axvspan(x0, x1, color="0.9", zorder=0)
    ax.set_xlabel("tool travel (mm)")
    ax.set_ylabel("force per unit width (N/mm)")
    ax.set_xlim(min(0, mm.min()), max(mm.max(), x1))
    # Single-sample spikes (a loose point driven deep into the tool) would flatten the picture: clip
    # the axis and say so.
    top = max(1.6 * (r["fc_ref"] if np.isfinite(r["fc_ref"]) else r["fc"]),
              1.2 * float(np.percentile(np.concatenate([fc, ff]), 99)))
    bottom = min(-0.05 * top, 1.2 * float(np.percentile(np.concatenate([fc, ff]), 1)))
    ax.set_ylim(bottom, top)
    peak = max(fc.max(), ff.max())
    if peak > top:
        k = int(np.argmax(np.maximum(fc, ff)))
        ax.annotate("clipped: peak %.0f N/mm at travel %.3f mm" % (peak, mm[k]), xy=(mm[k], top), xytext=(0.45, 0.76),
                    textcoords="axes fraction", fontsize=7, arrowprops=dict(arrowstyle="->", lw=0.6),
                    bbox=dict(boxstyle="round", fc="w", ec="0.6", lw=0.5))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", ncol=2)
    ax.set_title(title, fontsize=8)
    fig.tight_layout()
    f_png = os.path.join(results, tag + "_forces.png")
    fig.savefig(f_png, dpi=120)
    plt.close(fig)
    written = [f_png]

    if chip:
        Y, X = chip["Y"], chip["X"]
        mid = np.abs(X[:, 2] - np.median(X[:, 2])) < 0.25 * s["dx"]  # the middle layer (all layers coincide)
        x_tip = s["x0"] - s["speed"] * chip["t_last"]
        outline = tool_outline(wedge_polygon(math.radians(s["rake"]), math.radians(s["clearance"]), s["tool_height"],
                                             s["tool_length"]), s["edge_radius"])
        keep = mid & (Y[:, 0] > x_tip - 4 * s["h"]) & (Y[:, 0] < x_tip + 5 * s["h"]) & (Y[:, 1] > s["ly"] - 3 * s["h"]) \
            & (Y[:, 1] < s["ly"] + 7 * s["h"])
        fig, axs = plt.subplots(1, 2, figsize=(11.0, 5.0))
        size = max(2.0, 900.0 / max(1, keep.sum()) ** 0.5 * 0.6)
        def cap(v):  # colour scale to the 99th percentile of the points shown (a few extreme ones would flatten it)
            vals = v[keep][np.isfinite(v[keep])]
            return float(np.percentile(vals, 99)) if vals.size else None
        for ax, val, label, cmap, vmax in ((axs[0], chip["eqps"], "equivalent plastic strain", "viridis", cap(chip["eqps"])),
                                          (axs[1], chip["T"], "temperature (K)", "inferno", cap(chip["T"]))):
            sc = ax.scatter(Y[keep, 0] * 1e3, Y[keep, 1] * 1e3, c=val[keep], s=size, cmap=cmap, vmax=vmax,
                            edgecolors="none")
            fl = keep & chip["failed"]
            if fl.any():
                ax.scatter(Y[fl, 0] * 1e3, Y[fl, 1] * 1e3, s=size, facecolors="none", edgecolors="r", lw=0.5,
                           label="failed (D = %g)" % s["critical_damage"])
                ax.legend(fontsize=7, loc="lower left")
            ax.fill((x_tip + outline[:, 0]) * 1e3, (s["y0"] + outline[:, 1]) * 1e3, color="0.6", alpha=0.7)
            ax.axhline(s["ly"] * 1e3, color="k", lw=0.5, ls=":")
            ax.set_aspect("equal")
            ax.set_xlim((x_tip - 4 * s["h"]) * 1e3, (x_tip + 5 * s["h"]) * 1e3)
            ax.set_ylim((s["ly"] - 3 * s["h"]) * 1e3, (s["ly"] + 7 * s["h"]) * 1e3)
            ax.set_xlabel("x (mm)")
            ax.set_ylabel("y (mm)")
            fig.colorbar(sc, ax=ax, shrink=0.8, label=label + " (scale to the 99th percentile)", extend="max")
        fig.suptitle("deformed points, last record (t = %.3g us, travel %.3g mm); %s" % (
            chip["t_last"] * 1e6, (s["speed"] * chip["t_last"] - s["approach"]) * 1e3, title.replace("\n", ", ")),
            fontsize=7)
        fig.tight_layout()
        c_png = os.path.join(results, tag + "_chip.png")
        fig.savefig(c_png, dpi=120)
        plt.close(fig)
        written.append(c_png)
    print("  wrote %s" % ", ".join(written))


# ---- main ------------------------------------------------------------------------------------------------
def scene(a):
    h = a.h * 1e-3
    dx = h / VARIANTS[a.variant]
    w, friction, gf = workpiece_defaults(a)
    K = bulk_modulus(w)
    nx = int(round((a.cut_length + MARGIN) * h / dx))
    ny = int(round(WORK_HEIGHT * h / dx))
    nz = LAYERS
    rake, clear = math.radians(a.rake), math.radians(a.clearance)
    height, length, radius = TOOL_HEIGHT * h, TOOL_LENGTH * h, a.edge_radius * 1e-3
    inner = rounded_inner(wedge_polygon(rake, clear, height, length), radius)
    v_min = min(v for _, v in inner) - radius  # lowest point of the rounded tool, relative to the sharp tip
    u_min = min(u for u, _ in inner) - radius  # its foremost point (towards -x)
    lx, ly, lz = nx * dx, ny * dx, nz * dx
    y0 = ly - h - v_min                        # the tool's lowest point is h below the top surface
    gap = GAP_FACTOR * dx
    x0 = lx + gap - u_min                      # its foremost point starts gap clear of the right face
    # Travel before the tool touches the workpiece: from its foremost point at the workpiece's
    # height (y <= top), not above it (a negative rake leans the upper rake face forward).
    outline = tool_outline(wedge_polygon(rake, clear, height, length), radius, n_arc=64)
    dense = np.concatenate([np.linspace(outline[k], outline[k + 1], 50) for k in range(len(outline) - 1)])
    low = dense[dense[:, 1] + y0 <= ly]
    approach = gap + (low[:, 0].min() - u_min if len(low) else 0.0)
    cut = a.cut_length * h
    kpen = PENALTY_FACTOR * K / dx ** 2
    dt, dt_bonds, dt_pen = stable_dt(dx, K, w["rho"], kpen, nz)
    dt *= SAFETY
    # Steps: the cut's, rounded up to a whole number of Exodus records, each a whole number of force
    # samples, so that the last record and the last force sample fall on the last step; the final
    # time sits half a step past it (kerf takes floor(Final Time / dt) steps; its dt equals this
    # script's estimate to 6 digits).
    ffreq = max(1, int(round((approach + cut) / a.speed / dt / FORCE_SAMPLES)))
    freq = ffreq * (FORCE_SAMPLES // RECORDS)
    nsteps = int(math.ceil((approach + cut) / a.speed / dt / freq)) * freq
    tend = (nsteps + 0.5) * dt
    return dict(h=h, dx=dx, nx=nx, ny=ny, nz=nz, lx=lx, ly=ly, lz=lz, rake=a.rake, clearance=a.clearance,
                edge_radius=radius, friction=friction, speed=a.speed, tool_height=height, tool_length=length, x0=x0,
                y0=y0, approach=approach, cut=cut, kpen=kpen, dt=dt, dt_bonds=dt_bonds, dt_pen=dt_pen, tend=tend,
                nsteps=nsteps, freq=freq, ffreq=ffreq, damage=a.damage,
                critical_damage=a.critical_damage, fracture_energy=gf, contact=a.contact, v_min=v_min, workpiece=w,
                measured=measured(a.h) if a.material == DEFAULT_WORKPIECE else None)


def main():
    a = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    a.add_argument("--variant", default="coarse", choices=list(VARIANTS), help="coarse: dx = h/4, fine: dx = h/8, xfine: dx = h/16")
    a.add_argument("--h", type=float, default=0.10, help="uncut chip thickness (mm; measured: 0.04, 0.10, 0.20)")
    a.add_argument("--speed", type=float, default=DEFAULTS["speed"], help="cutting speed (m/s; the experiment's is 1.17)")
    a.add_argument("--rake", type=float, default=DEFAULTS["rake"], help="rake angle (degrees)")
    a.add_argument("--clearance", type=float, default=DEFAULTS["clearance"], help="clearance angle (degrees)")
    a.add_argument("--edge-radius", type=float, default=DEFAULTS["edge_radius"], help="cutting-edge radius (mm)")
    a.add_argument("--material", default=DEFAULT_WORKPIECE, choices=sorted(WORKPIECES),
                   help="the workpiece: ti6al4v (the measured case) or aisi4340 (steel; no measurement here)")
    a.add_argument("--friction", type=float, default=None, help="Coulomb friction on the tool (default: the "
                   "workpiece's, 0.35)")
    a.add_argument("--cut-length", type=float, default=DEFAULTS["cut_length"], help="tool travel in the workpiece / h")
    a.add_argument("--damage", default=DEFAULTS["damage"], choices=["johnson-cook", "none"],
                   help="Johnson-Cook ductile damage (failed points are released) or none")
    a.add_argument("--critical-damage", type=float, default=DEFAULTS["critical_damage"],
                   help="Johnson-Cook damage at which a point fails (Kerf's Critical Damage, default 1)")
    a.add_argument("--fracture-energy", type=float, default=None,
                   help="G_f (J/m^2) of the Johnson-Cook damage evolution (Kerf's Fracture Energy; default the "
                        "workpiece's, from its K_IC: 23500 for Ti6Al4V, 16100 for AISI 4340; 0: none, the point fails "
                        "when the Johnson-Cook sum reaches the Critical Damage)")
    a.add_argument("--contact", action="store_true",
                   help="add Short Range Force contact (Broken Bonds: Touch) so that failed points still repel")
    a.add_argument("--run", action="store_true", help="run kerf and post-process")
    a.add_argument("--plot-only", action="store_true", help="post-process an earlier run again")
    a.add_argument("--check", type=float, metavar="FC_TOL",
                   help="with --run or --plot-only: exit 1 unless the steady cutting force is within this fraction of "
                        "the measurement, the force history is finite and the whole cut ran (the regression test)")
    a.add_argument("--check-chip", choices=["continuous", "segmented"],
                   help="with --run or --plot-only: exit 1 unless the chip has this form (README.md, \"Chip form\"), "
                        "the force history is finite and the whole cut ran")
    a.add_argument("--np", type=int, default=1, help="MPI ranks (the forces agree with a serial run to round-off)")
    a.add_argument("--kerf", default=os.path.join(HERE, "..", "..", "build", "kerf"))
    a.add_argument("--out", default=None, help="run folder (default results/<tag>)")
    args = a.parse_args()

    s = scene(args)
    tag = tag_of(args.variant, args.h, args)
    results = os.path.join(HERE, "results")
    out = args.out or os.path.join(results, tag)
    if args.out:  # a run elsewhere (a regression test) keeps its CSV and PNGs there too
        results = os.path.abspath(out)
    os.makedirs(out, exist_ok=True)
    if args.plot_only:
        r = postprocess(out, results, tag, s)
        if args.check is not None or args.check_chip is not None:
            check(r, args.check, args.check_chip, s["h"])
        return

    pts = lattice(s["dx"], s["nx"], s["ny"], s["nz"])
    write_mesh(os.path.join(out, "cutting.txt"), pts, s["dx"], s["nx"], s["ny"], s["nz"])
    fixed = np.nonzero((pts[:, 1] < FIXED_ROWS * s["dx"]) | (pts[:, 0] < FIXED_ROWS * s["dx"]))[0] + 1
    write_node_set(os.path.join(out, "cutting_fixed.txt"), fixed,
                   "held points (bottom %d rows and left %d columns)" % (FIXED_ROWS, FIXED_ROWS))
    with open(os.path.join(out, "cutting.yaml"), "w") as f:
        f.write(deck_text(s))
    print("wrote %s/cutting.{yaml,txt}: %d points (%d x %d x %d), dx = %.4g um, horizon %.4g um, workpiece "
          "%.4g x %.4g x %.4g mm, %d held" % (out, len(pts), s["nx"], s["ny"], s["nz"], s["dx"] * 1e6,
                                             HORIZON_FACTOR * s["dx"] * 1e6, s["lx"] * 1e3, s["ly"] * 1e3, s["lz"] * 1e3,
                                             len(fixed)))
    print("tool: tip at x = %.4g mm - %g m/s t, y = %.4g mm (lowest point %.4g mm = top - h); cut %.4g mm (%g h) in "
          "%.4g us" % (s["x0"] * 1e3, s["speed"], s["y0"] * 1e3, (s["y0"] + s["v_min"]) * 1e3, s["cut"] * 1e3,
                       args.cut_length, s["tend"] * 1e6))
    print("expected dt = %.4g s (bonds %.4g, tool penalty %.4g, x %.2g): %d steps, a record every %d steps, "
          "a force sample every %d" % (s["dt"], s["dt_bonds"], s["dt_pen"], SAFETY, s["nsteps"], s["freq"], s["ffreq"]))
    if not args.run:
        return

    cmd = kerf_command(args.kerf, "cutting.yaml", args.np)
    returncode, wall, logtext = run_kerf(cmd, out)
    if returncode != 0:
        print("kerf failed (exit %d) after %.1f s; the end of %s/kerf.log:\n%s" % (returncode, wall, out,
                                                                                  logtext[-1500:]))
        # kerf keeps the outputs up to the last record before a blow-up: reduce what there is
        try:
            postprocess(out, results, tag, s, "FAILED after %.1f s wall" % wall)
        except (SystemExit, Exception) as e:  # noqa: BLE001 - the diagnosis is best effort
            print("cutting.py: no post-processing of the failed run (%s)" % e)
        sys.exit(1)
    info = run_summary(logtext, wall, s["dt"])
    warnings = [l.strip() for l in logtext.splitlines() if l.startswith("warning")]
    if warnings:  # kerf warns at the first occurrence and at each doubling: the last says most
        info += "\n  kerf: %d warning(s), the last: %s" % (len(warnings), warnings[-1])
    r = postprocess(out, results, tag, s, info)
    if args.check is not None or args.check_chip is not None:
        check(r, args.check, args.check_chip, s["h"])


# --check-chip: a continuous chip is sheared evenly, a segmented one concentrates its strain into
# bands between segments and its force oscillates once per segment (README.md, "Chip form"; the
# measured ratios are 1.4-2.6 for the continuous chips, 7.7 for the segmented one).
CONTINUOUS_MAX_LOCALIZATION = 3.0
SEGMENTED_MIN_LOCALIZATION = 4.0
SEGMENT_PERIOD_RANGE = (0.5, 1.5)  # the Fc fluctuation's dominant period / h


def chip_form_ok(r, form, h):
    """Whether the run's chip has the form asked for, and the figures that say so."""
    loc, period = r.get("localization", float("nan")), r["fc_period"] / h
    if form == "continuous":
        return loc < CONTINUOUS_MAX_LOCALIZATION, "chip strain localization %.1f (continuous below %.1f)" % (
            loc, CONTINUOUS_MAX_LOCALIZATION)
    ok = loc > SEGMENTED_MIN_LOCALIZATION and SEGMENT_PERIOD_RANGE[0] <= period <= SEGMENT_PERIOD_RANGE[1]
    return ok, "chip strain localization %.1f (segmented above %.1f), Fc period %.2f h (segmented in %g-%g h)" % (
        loc, SEGMENTED_MIN_LOCALIZATION, period, SEGMENT_PERIOD_RANGE[0], SEGMENT_PERIOD_RANGE[1])


def check(r, fc_tol, chip_form, h):
    """The regression test's verdict: a finite force history, the whole cut run (no blow-up), the
    tool CSV's cutting and thrust columns equal to Fx and Fy (the wedge's named components for this
    set-up), and as asked the steady cutting force within fc_tol of the measurement and the chip's
    form."""
    ok = r["finite"] and r["complete"] and r["named"]
    parts = ["finite" if r["finite"] else "NOT FINITE", "whole cut" if r["complete"] else "CUT SHORT",
             "cutting = Fx, thrust = Fy" if r["named"] else "NAMED COLUMNS WRONG"]
    if fc_tol is not None:
        if not np.isfinite(r["fc_ref"]):
            sys.exit("cutting.py: --check needs a measurement, and there is none for this workpiece")
        err = abs(r["fc"] - r["fc_ref"]) / r["fc_ref"]
        ok = ok and err <= fc_tol
        parts.insert(0, "cutting force error %.1f%% (limit %.1f%%)" % (100 * err, 100 * fc_tol))
    if chip_form is not None:
        form_ok, text = chip_form_ok(r, chip_form, h)
        ok = ok and form_ok
        parts.append(text)
    print("check: %s: %s" % (", ".join(parts), "ok" if ok else "FAILED"))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
