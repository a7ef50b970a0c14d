"""e. Run time against error, on problems with a known answer (see bench/README.md):

  wave     uniaxial-strain P wave in a laterally constrained bar: front speed vs sqrt((K+4G/3)/rho)
  elastic  strain energy density of a uniaxial strain u_x = eps x vs (K/2 + 2G/3) eps^2
  break    two points moving apart: time of the first Damage > 0 record vs asin(v_c/v)/omega
"""
import math

from . import decks
from .decks import DENSITY, BULK, SHEAR
from .exodus import Exodus

RATIOS = (2.015, 3.015, 4.015)
MATERIALS = (("LPS", "Elastic"), ("PMB", "Elastic Bond Based"), ("PALS", "Pals"))
C_P = math.sqrt((BULK + 4.0 * SHEAR / 3.0) / DENSITY)        # 5477 m/s
W_UNIAXIAL = BULK / 2.0 + 2.0 * SHEAR / 3.0                  # energy density / eps^2 (Pa)

# wave: bar 64 mm long, 8 mm x 8 mm, pulled at v0 on a grip at x = 0, u_y = u_z = 0 everywhere
WAVE_L, WAVE_W, WAVE_V0 = 0.064, 0.008, 1.0
# elastic: cube of 12 mm, eps = 1e-4
CUBE_L, EPS = 0.012, 1.0e-4
# break: Peridigm's BondBreakingInitialVelocity pair: K 130 GPa, G 60 GPa, rho 7800, s_c 0.02, |xi| 1 m
BRK_K, BRK_G, BRK_SC, BRK_XI = 130.0e9, 60.0e9, 0.02, 1.0
BRK_OMEGA = math.sqrt(36.0 * BRK_K / (DENSITY * BRK_XI ** 2))  # two-point LPS: d'' = -(36K/(rho xi^2)) d
BRK_VC = BRK_SC * BRK_XI * BRK_OMEGA / 2.0                     # 244.949 m/s (REFERENCE.md)
BRK_V = 2.0 * BRK_VC
BRK_TB = math.asin(BRK_VC / BRK_V) / BRK_OMEGA                 # 2.1377e-5 s


def wave_spacings(quick):
    return (0.002, 0.001) if quick else (0.002, 0.004 / 3.0, 0.001, 0.002 / 3.0, 0.0005)


def cube_sizes(quick):
    return (12, 18, 24) if quick else (12, 18, 24, 36, 48)


def break_steps(quick):
    return (10, 30, 100, 300, 1000) if quick else (10, 30, 100, 300, 1000, 3000, 10000)


# ---------------------------------------------------------------------------------------------
def wave_deck(dx, ratio, model):
    nx, ny = int(round(WAVE_L / dx)), int(round(WAVE_W / dx))
    grip = int(math.ceil(ratio))  # grip cells: at least one horizon thick
    pts = decks.lattice_points(nx, ny, ny, dx, lambda i, j, k: 1 if i < grip else 2)
    horizon = ratio * dx
    safety = 0.5
    dt_est = horizon * math.sqrt(DENSITY / (18.0 * BULK))  # Silling-Askari for a full sphere
    t_end = 0.85 * WAVE_L / C_P
    freq = max(1, int(t_end / (safety * dt_est) / 16))
    bcs = {"Pull": decks.bc("Prescribed Displacement", "x", "%r*t" % WAVE_V0, "block_1")}
    for b in ("block_1", "block_2"):
        for c in ("y", "z"):
            bcs["Fix %s %s" % (c, b)] = decks.bc("Prescribed Displacement", c, "0.0", b)
    text = decks.deck(decks.text_file("bar.txt"), {"Steel": decks.material(model)},
                      {"All": {"Block Names": "block_1 block_2", "Material": "Steel", "Horizon": horizon}},
                      bcs=bcs, solver=decks.verlet(t_end, safety=safety),
                      output=decks.output("bar", ["Velocity"], freq))
    return text, {"bar.txt": pts}


def wave_front(work, rc, err, dx):
    ex = Exodus(work + "/bar.e")
    mid = WAVE_W / 2.0
    axis = [i for i in range(len(ex.x)) if abs(ex.y[i] - mid) < 0.51 * dx + 1e-12 and abs(ex.z[i] - mid) < 0.51 * dx + 1e-12]
    xs = sorted(set(round(ex.x[i] / dx * 2.0) for i in axis))  # half-cell units
    vel = ex.nodal("VelocityX")
    fronts = []
    for rec, t in enumerate(ex.times):
        if t <= 0:
            continue
        vx = vel[rec]
        n = len(ex.x)
        by_x = {}
        for i in axis:
            by_x.setdefault(round(ex.x[i] / dx * 2.0), []).append(vx[i])
        prof = [(k * dx / 2.0, sum(by_x[k]) / len(by_x[k])) for k in xs]
        # the front: the farthest station where v >= v0/2, interpolated to the next station
        xf = None
        for a in range(len(prof) - 1, 0, -1):
            if prof[a - 1][1] >= WAVE_V0 / 2.0 > prof[a][1]:
                (x0, v0), (x1, v1) = prof[a - 1], prof[a]
                xf = x0 + (v0 - WAVE_V0 / 2.0) / (v0 - v1) * (x1 - x0)
                break
        if xf is not None:
            fronts.append((t, xf))
    sel = [(t, x) for t, x in fronts if 0.25 * WAVE_L <= x <= 0.75 * WAVE_L]
    if len(sel) < 3:
        return {"speed": float("nan"), "records_used": len(sel)}
    n = len(sel)
    mt, mx = sum(t for t, _ in sel) / n, sum(x for _, x in sel) / n
    c = sum((t - mt) * (x - mx) for t, x in sel) / sum((t - mt) ** 2 for t, _ in sel)
    return {"speed": c, "records_used": n}


def elastic_deck(n, ratio, model):
    dx = CUBE_L / n
    text = decks.deck(decks.box(n, dx), {"Steel": decks.material(model)},
                      {"All": {"Block Names": "block_1", "Material": "Steel", "Horizon": ratio * dx}},
                      bcs={"Stretch": decks.bc("Initial Displacement", "x", "%r*x" % EPS)},
                      solver=decks.verlet(1.5e-12, dt=1.0e-12),
                      output=decks.output("cube", ["Stored_Elastic_Energy", "Global_Strain_Energy", "Volume"], 1000))
    return text, None


def elastic_energy(work, rc, err, n, ratio):
    ex = Exodus(work + "/cube.e")
    w, v = ex.element("Stored_Elastic_Energy")[0], ex.element("Volume")[0]
    dx = CUBE_L / n
    d = ratio * dx
    inner = [i for i in range(len(w)) if min(ex.x[i], ex.y[i], ex.z[i], CUBE_L - ex.x[i], CUBE_L - ex.y[i],
                                             CUBE_L - ex.z[i]) > d]
    exact = W_UNIAXIAL * EPS ** 2
    w_in = sum(w[i] for i in inner) / sum(v[i] for i in inner) if inner else float("nan")
    w_body = ex.global_var("Global_Strain_Energy")[0] / sum(v)
    return {"interior_points": len(inner), "w_interior": w_in, "w_body": w_body,
            "err_interior": w_in / exact - 1.0, "err_body": w_body / exact - 1.0}


def break_deck(nsteps):
    dt = BRK_TB / (nsteps + 0.37)  # the break falls 37% into step nsteps + 1, not on a step
    pts = "0 0 0 1 1.05\n0 %r 0 2 1.05\n" % BRK_XI
    text = decks.deck(decks.text_file("pair.txt"),
                      {"Pair": decks.material("Elastic", bulk=BRK_K, shear=BRK_G)},
                      {"All": {"Block Names": "block_1 block_2", "Material": "Pair", "Damage Model": "Stretch",
                               "Horizon": 1.5 * BRK_XI}},
                      bcs={"Down": decks.bc("Initial Velocity", "y", "%r" % -BRK_V, "block_1"),
                           "Up": decks.bc("Initial Velocity", "y", "%r" % BRK_V, "block_2")},
                      damage={"Stretch": {"Damage Model": "Critical Stretch", "Critical Stretch": BRK_SC}},
                      solver=decks.verlet(1.3 * BRK_TB, dt=dt),
                      output=decks.output("pair", ["Damage"], 1))
    return text, {"pair.txt": pts}, dt


def break_time(work, rc, err):
    ex = Exodus(work + "/pair.e")
    dmg = ex.element("Damage")
    for t, d in zip(ex.times, dmg):
        if max(d) > 0:
            return {"t_break": t}
    return {"t_break": float("nan")}


# ---------------------------------------------------------------------------------------------
def run(runner, cfg):
    rows = []

    def one(problem, case, text, files, analyze, **fields):
        # no load wait: these runs are short and many; each row still records the load during it
        r = runner.run("e", case, text, files=files, analyze=analyze, wait=False)
        a = r.get("analysis", {}) or {}
        row = dict(problem=problem, case=case, ok=r["ok"], wall_s=float(r["wall_s"]), points=r.get("points", ""),
                   bonds=r.get("bonds", ""), steps=r.get("steps", ""), dt_s=r.get("dt_s", ""),
                   force_s=r.get("force_s", ""), others_cpus_during=r.get("others_cpus_during", ""),
                   error=r.get("error", "") or a.get("analysis_error", ""))
        row.update(fields)
        row.update(a)
        rows.append(row)
        return row

    for label, model in MATERIALS:
        for ratio in RATIOS:
            for dx in wave_spacings(cfg.quick):
                text, files = wave_deck(dx, ratio, model)
                row = one("wave", "wave_%s_r%.0f_dx%.3gmm" % (label, ratio, dx * 1e3), text, files,
                          lambda w, rc, err, dx=dx: wave_front(w, rc, err, dx),
                          material=label, ratio=ratio, dx_m=dx, exact=C_P)
                if "speed" in row:
                    row["measured"] = row["speed"]
                    row["rel_error"] = row["speed"] / C_P - 1.0
    for label, model in MATERIALS:
        for ratio in RATIOS:
            for n in cube_sizes(cfg.quick):
                text, files = elastic_deck(n, ratio, model)
                row = one("elastic", "elastic_%s_r%.0f_n%d" % (label, ratio, n), text, files,
                          lambda w, rc, err, n=n, ratio=ratio: elastic_energy(w, rc, err, n, ratio),
                          material=label, ratio=ratio, dx_m=CUBE_L / n, exact=W_UNIAXIAL * EPS ** 2)
                if "w_body" in row:
                    row["measured"] = row["w_interior"]
                    row["rel_error"] = row["err_interior"]
    for nsteps in break_steps(cfg.quick):
        text, files, dt = break_deck(nsteps)
        row = one("break", "break_%d" % nsteps, text, files, break_time, material="LPS", ratio="", dx_m="",
                  dt_set=dt, exact=BRK_TB)
        row["t_record_expected"] = math.ceil(BRK_TB / dt) * dt  # the first record at or after t_b
        if "t_break" in row:
            row["measured"] = row["t_break"]
            row["integrator_error"] = (row["t_break"] - row["t_record_expected"]) / BRK_TB
            row["rel_error"] = row["t_break"] / BRK_TB - 1.0
    return rows


FIELDS = ["problem", "case", "material", "ratio", "dx_m", "dt_set", "points", "bonds", "steps", "dt_s", "exact",
          "measured", "rel_error", "speed", "records_used", "interior_points", "w_interior", "w_body",
          "err_interior", "err_body", "t_break", "t_record_expected", "integrator_error", "wall_s", "force_s", "others_cpus_during", "ok", "error"]
