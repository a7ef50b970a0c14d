"""h. Stability stress tests (PASS/FAIL lines in the summary; see bench/README.md):

  energy    energy balance of a free elastic block over many Verlet steps (drift < 1e-4)
  critical  the critical 'Fixed dt' by bisection; 0.9x runs (exit 0), 1.1x is caught (exit 3,
            'solution blew up' message, no NaN in the output file by ncdump)
  noise     random nodal displacement noise on a free block, LPS and PMB: total energy within 1%
            of the initial energy
"""
import math
import os
import shutil
import subprocess

from . import decks
from .exodus import Exodus

DX = 1.0e-3
RATIO = 3.015
ENERGY_DRIFT_LIMIT = 1.0e-4
NOISE_LIMIT = 0.01


def block_deck(n, model, steps=None, dt=None, t_end=None, disp=None, freq=10, variables=None, safety=None):
    """A free n^3 block (spacing DX), LPS or PMB, with an initial displacement field `disp`
    (dict coordinate -> expression) and no velocity."""
    bcs = {}
    for c, expr in (disp or {}).items():
        bcs["Initial %s" % c] = decks.bc("Initial Displacement", c, expr)
    if t_end is None:
        t_end = (steps + 0.5) * dt
    return decks.deck(decks.box(n, DX), {"Steel": decks.material(model)},
                      {"All": {"Block Names": "block_1", "Material": "Steel", "Horizon": RATIO * DX}},
                      bcs=bcs, solver=decks.verlet(t_end, dt=dt, safety=safety),
                      output=decks.output("block", variables or ["Global_Kinetic_Energy", "Global_Strain_Energy"],
                                          freq))


def energies(work):
    ex = Exodus(os.path.join(work, "block.e"))
    ke, se = ex.global_var("Global_Kinetic_Energy"), ex.global_var("Global_Strain_Energy")
    return ex.times, [a + b for a, b in zip(ke, se)], ke, se


def energy_figures(work, rc, err):
    t, e, ke, se = energies(work)
    n = len(e)
    tenth = max(1, n // 10)
    first, last = sum(e[:tenth]) / tenth, sum(e[-tenth:]) / tenth
    mean = sum(e) / n
    return {"records": n, "e0": e[0], "e_mean": mean, "drift": (last - first) / mean,
            "oscillation": (max(e) - min(e)) / mean, "max_dev_from_e0": max(abs(x - e[0]) for x in e) / e[0],
            "e_max_over_e0": max(e) / e[0], "series": (t, e, ke, se)}


REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
IMPACT_GAP = 3.0e-4   # m: points of different cubes closer than this mean contact failed
IMPACT_SPEEDS = (50, 250, 1000, 2000, 4000)  # closing speeds, m/s


def closest_approach(work, rc, err):
    """Closest distance between points of block 1 and block 2 over all records (current positions),
    and whether the cubes' centroids kept their order along x."""
    ex = Exodus(os.path.join(work, "impact.e"))
    n1 = ex.nc.dim("num_el_in_blk1")
    ux, uy, uz = ex.nodal("DisplacementX"), ex.nodal("DisplacementY"), ex.nodal("DisplacementZ")
    closest, order = float("inf"), True
    n = len(ex.x)
    for r in range(len(ex.times)):
        pos = [(ex.x[k] + ux[r][k], ex.y[k] + uy[r][k], ex.z[k] + uz[r][k]) for k in range(n)]
        a, b = pos[:n1], pos[n1:]
        order = order and sum(p[0] for p in a) / len(a) < sum(p[0] for p in b) / len(b)
        for p in a:
            for q in b:
                d = math.sqrt((p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2 + (p[2] - q[2]) ** 2)
                closest = min(closest, d)
    return {"closest_m": closest, "order_kept": order, "records": len(ex.times)}


def impact(runner, cfg):
    """(iii) two steel cubes closing at increasing speeds (regression/contact/impact.yaml): the
    speed up to which contact keeps them apart."""
    deck = open(os.path.join(REPO, "regression", "contact", "impact.yaml")).read()
    cubes = open(os.path.join(REPO, "regression", "contact", "two_cubes.txt")).read()
    out = []
    for closing in (IMPACT_SPEEDS[:3] if cfg.quick else IMPACT_SPEEDS):
        half, final = closing / 2.0, 8.0e-3 / closing
        text = deck.replace("-SPEED", "-%r" % half).replace('"SPEED"', '"%r"' % half).replace("FINAL", repr(final))
        rr = runner.run("h", "impact_%dmps" % closing, text, files={"two_cubes.txt": cubes}, analyze=closest_approach,
                        wait=False)
        a = rr.get("analysis") or {}
        held = rr["rc"] == 0 and a.get("order_kept") and a.get("closest_m", 0) >= IMPACT_GAP
        out.append(dict(closing=closing, row=rr, held=bool(held), **a))
    return out


def run(runner, cfg):
    res = {}
    res["impact"] = impact(runner, cfg)
    noise = {"x": decks.noise(1.0e-7, 0.0), "y": decks.noise(1.0e-7, 1.7), "z": decks.noise(1.0e-7, 3.1)}

    # (i) energy balance: 8^3 block, a breathing initial displacement, Kerf's stable time step
    steps = 20000 if cfg.quick else 100000
    expansion = {"x": "1.0e-4*(x-0.004)", "y": "5.0e-5*(y-0.004)", "z": "-3.0e-5*(z-0.004)"}
    probe = runner.run("h", "energy_probe", block_deck(8, "Elastic", t_end=1.5e-12, dt=1e-12, disp=expansion),
                       wait=False, quiet=True)
    stable = probe.get("stable_dt_s") or 1.0e-7
    deck = block_deck(8, "Elastic", t_end=(steps + 0.5) * stable, disp=expansion, freq=20)
    r = runner.run("h", "energy_%dsteps" % steps, deck, analyze=energy_figures)
    res["energy"] = dict(row=r, steps=steps, stable=stable, **(r.get("analysis") or {}))
    # the same at half the time step (information: how the figures scale with dt)
    deck = block_deck(8, "Elastic", t_end=(steps + 0.5) * stable * 0.5, disp=expansion, freq=20, safety=0.5)
    r = runner.run("h", "energy_%dsteps_sf0.5" % steps, deck, analyze=energy_figures)
    res["energy_half"] = dict(row=r, steps=steps, stable=stable * 0.5, **(r.get("analysis") or {}))

    # (ii) critical time step by bisection on Fixed dt (8^3 block with displacement noise)
    nsteps = 1000 if cfg.quick else 2000
    iters = 7 if cfg.quick else 10
    probe = runner.run("h", "critical_probe", block_deck(8, "Elastic", steps=1, dt=1e-9, disp=noise), wait=False)
    sa = probe.get("stable_dt_s") or 1.0e-7
    trials = []

    def trial(dt, tag):
        rr = runner.run("h", "dt_%s" % tag, block_deck(8, "Elastic", steps=nsteps, dt=dt, disp=noise, freq=nsteps),
                        wait=False, quiet=True)
        trials.append((dt, rr["rc"]))
        return rr["rc"]

    lo, hi = 0.5 * sa, 4.0 * sa
    lo_rc, hi_rc = trial(lo, "lo"), trial(hi, "hi")
    bracket_ok = lo_rc == 0 and hi_rc == 3
    if bracket_ok:
        for k in range(iters):
            mid = 0.5 * (lo + hi)
            if trial(mid, "bisect%d" % k) == 0:
                lo = mid
            else:
                hi = mid
    crit = 0.5 * (lo + hi)
    checks = {}
    for factor in (0.9, 1.1):
        dt = factor * crit
        rr = runner.run("h", "dt_%.1fx_critical" % factor,
                        block_deck(8, "Elastic", steps=nsteps, dt=dt, disp=noise, freq=max(1, nsteps // 20),
                                   variables=["Displacement", "Global_Kinetic_Energy", "Global_Strain_Energy"]),
                        wait=False, analyze=nan_check, expect_rc=3 if factor > 1 else 0)
        checks[factor] = rr
    res["critical"] = dict(sa=sa, lo=lo, hi=hi, crit=crit, trials=trials, bracket_ok=bracket_ok, nsteps=nsteps,
                           checks=checks)

    # (v) random perturbation growth, LPS and PMB, 10^3 block, Kerf's stable estimate
    nsteps = 5000 if cfg.quick else 20000
    res["noise"] = {}
    for label, model in (("LPS", "Elastic"), ("PMB", "Elastic Bond Based")):
        noise6 = {"x": decks.noise(1.0e-6, 0.0), "y": decks.noise(1.0e-6, 1.7), "z": decks.noise(1.0e-6, 3.1)}
        probe = runner.run("h", "noise_probe_%s" % label, block_deck(10, model, t_end=1.5e-12, dt=1e-12, disp=noise6),
                           wait=False, quiet=True)
        st = probe.get("stable_dt_s") or 1.0e-7
        for safety in (1.0, 0.5, 0.25):
            rr = runner.run("h", "noise_%s_sf%g" % (label, safety),
                            block_deck(10, model, t_end=(nsteps + 0.5) * st * safety, disp=noise6, freq=10,
                                       safety=safety if safety != 1.0 else None),
                            wait=False, analyze=energy_figures)
            res["noise"][(label, safety)] = dict(row=rr, steps=nsteps, **(rr.get("analysis") or {}))
    return res


def nan_check(work, rc, err):
    """ncdump the output file and look for NaN / inf values (ncdump prints NaN as NaN)."""
    path = os.path.join(work, "block.e")
    out = {"has_file": os.path.exists(path), "blew_up_message": "solution blew up" in err}
    ncdump = shutil.which("ncdump")
    if out["has_file"] and ncdump:
        p = subprocess.run([ncdump, "-v", "vals_nod_var1,vals_nod_var2,vals_nod_var3,vals_glo_var", path],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
        text = p.stdout.lower()
        out["ncdump_ok"] = p.returncode == 0
        out["nan_in_file"] = ("nan" in text.split("data:", 1)[-1]) or ("inf" in text.split("data:", 1)[-1])
        try:
            out["records"] = len(Exodus(path).times)
        except Exception as ex:
            out["records"] = "unreadable: %s" % ex
    elif not ncdump:
        out["ncdump_ok"] = False
    msg = [l for l in err.splitlines() if "blew up" in l]
    out["message"] = msg[0].strip() if msg else ""
    return out


def pass_fail(ok):
    return "**PASS**" if ok else "**FAIL**"


def finite(v):
    return isinstance(v, float) and not math.isnan(v) and not math.isinf(v)
