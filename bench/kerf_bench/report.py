"""CSV files, PNG plots and summary.md sections of benchmarks e-i."""
import csv
import math
import os
import re

from . import accuracy, core, plots, skip, stability, throughput
from .core import e, f, loglog_slope, best_row, PERIDIGM_RATE


def write_rows(path, rows, fields):
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=fields, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: core.fmt_csv(r.get(k, "")) for k in fields})


def mark(r):
    v = r.get("others_cpus_during", "")
    return "n/a" if v == "" else ("%.2f *" % v if v > core.BUSY_LIMIT else "%.2f" % v)


# ---------------------------------------------------------------------------------------------
def section_e(rows, outdir, cfg, files):
    write_rows(os.path.join(outdir, "e_accuracy.csv"), rows, accuracy.FIELDS)
    files.append(("e_accuracy.csv", "one row per accuracy run: problem, resolution, measured and exact value, "
                                    "relative error, wall time"))
    L = ["## e. Run time against error (problems with a known answer)", ""]
    L.append("Each problem sweeps the resolution Δx at δ/Δx = 2.015, 3.015, 4.015 (or, for the bond break, "
             "the time step). Error = measured / exact − 1; the slope is the least-squares slope of "
             "log|error| against log Δx (or log dt). Wall time is the whole kerf run (setup, stepping, output). "
             "A Pareto plot per problem shows |error| against wall time.")
    L.append("")
    for problem, title, exact_text, png in (
            ("wave", "wave speed in a laterally constrained bar",
             "c_P = sqrt((K + 4G/3)/ρ) = %.1f m/s (uniaxial strain)" % accuracy.C_P, "e_wave_pareto.png"),
            ("elastic", "elastic constants from a static uniaxial strain",
             "W = (K/2 + 2G/3) ε² = %s J/m³ at ε = %g" % (e(accuracy.W_UNIAXIAL * accuracy.EPS ** 2, 4), accuracy.EPS),
             "e_elastic_pareto.png")):
        sel = [r for r in rows if r["problem"] == problem]
        L.append("### %s" % title)
        L.append("")
        L.append("Exact: %s." % exact_text)
        L.append("")
        if problem == "wave":
            L.append("| material | δ/Δx | Δx (mm) | points | steps | front speed (m/s) | error | wall (s) | others (CPUs) |")
            L.append("|---|---|---|---|---|---|---|---|---|")
            for r in sel:
                L.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                    r["material"], f(r["ratio"], 3), f(r["dx_m"] * 1e3, 3), r.get("points", ""), r.get("steps", ""),
                    f(r.get("speed", float("nan")), 1), e(r.get("rel_error", float("nan"))), f(r["wall_s"], 2),
                    mark(r) if r["ok"] else "failed: %s" % r["error"]))
        else:
            L.append("| material | δ/Δx | Δx (mm) | points | interior points | W interior / exact − 1 | "
                     "W whole body / exact − 1 | wall (s) | others (CPUs) |")
            L.append("|---|---|---|---|---|---|---|---|---|")
            for r in sel:
                L.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                    r["material"], f(r["ratio"], 3), f(r["dx_m"] * 1e3, 3), r.get("points", ""),
                    r.get("interior_points", ""), e(r.get("err_interior", float("nan"))),
                    e(r.get("err_body", float("nan"))), f(r["wall_s"], 2),
                    mark(r) if r["ok"] else "failed: %s" % r["error"]))
        L.append("")
        series = []
        for mat, _ in accuracy.MATERIALS:
            for ratio in accuracy.RATIOS:
                g = [r for r in sel if r["material"] == mat and r["ratio"] == ratio and r["ok"]]
                keys = ["rel_error"] + (["err_body"] if problem == "elastic" else [])
                for key in keys:
                    pts = [(r["dx_m"], r.get(key)) for r in g if core_finite(r.get(key))]
                    s, r2 = loglog_slope([p[0] for p in pts], [abs(p[1]) for p in pts])
                    what = {"rel_error": "interior" if problem == "elastic" else "front speed", "err_body": "whole body"}[key]
                    L.append("- %s, δ/Δx = %s, %s: slope of log|error| vs log Δx = **%s** (R² %s); error at the finest "
                             "Δx %s" % (mat, f(ratio, 3), what, f(s, 2), f(r2, 3),
                                        e(min(pts)[1]) if pts else "n/a"))
                    series.append(("%s δ/Δx=%.0f %s" % (mat, ratio, what), [(r["wall_s"], r.get(key)) for r in g
                                                                            if core_finite(r.get(key))]))
        name = plots.pareto(outdir, png, "%s\n|error| against run time, one point per Δx" % title, series)
        if name:
            files.append((name, "Pareto plot of %s" % title))
            L.append("")
            L.append("![%s](%s)" % (title, name))
        L.append("")
    # bond break
    sel = [r for r in rows if r["problem"] == "break"]
    L.append("### two-point bond breaking (time-step sweep)")
    L.append("")
    L.append("Two points |ξ| = 1 m apart (Peridigm's BondBreakingInitialVelocity pair: LPS, K = 130 GPa, G = 60 GPa, "
             "ρ = 7800, s_c = 0.02) move apart at ±v = ±2 v_c. The bond is a linear spring for the relative "
             "displacement d: d'' = −ω² d with ω² = 36K/(ρ|ξ|²), so d(t) = (2v/ω) sin ωt and the bond breaks "
             "when d = s_c|ξ|, at t_b = asin(v_c/v)/ω = %s s (v_c = s_c|ξ|ω/2 = %.3f m/s, REFERENCE.md's 244.949). "
             "Measured: the time of the first output record (one per step) with Damage > 0; so the error is "
             "between 0 and one step plus the integrator's error." % (e(accuracy.BRK_TB, 6), accuracy.BRK_VC))
    L.append("")
    L.append("| dt (s) | t_b / dt | first Damage > 0 at (s) | error | first record at or after t_b (s) | "
             "error beyond that record's (steps' worth) | wall (s) |")
    L.append("|---|---|---|---|---|---|---|")
    for r in sel:
        L.append("| %s | %s | %s | %s | %s | %s | %s |" % (
            e(r.get("dt_set", float("nan"))), f(accuracy.BRK_TB / r["dt_set"], 2), e(r.get("t_break", float("nan")), 6),
            e(r.get("rel_error", float("nan"))), e(r.get("t_record_expected", float("nan")), 6),
            f((r.get("t_break", float("nan")) - r["t_record_expected"]) / r["dt_set"], 0), f(r["wall_s"], 2)))
    pts = [(r["dt_set"], r["rel_error"]) for r in sel if core_finite(r.get("rel_error")) and r["rel_error"] != 0]
    s, r2 = loglog_slope([p[0] for p in pts], [abs(p[1]) for p in pts])
    L.append("")
    L.append("- slope of log|error| vs log dt: **%s** (R² %s); 1 is expected from the record quantization "
             "(the break is seen at the end of the step in which it happens); the last column says how many steps "
             "later than that record the break was seen (0: the integrator's error is below one step)." % (
                 f(s, 2), f(r2, 3)))
    name = plots.pareto(outdir, "e_break_pareto.png", "two-point bond break\n|error of the break time| against run time, one point per dt",
                        [("LPS, dt sweep", [(r["wall_s"], r.get("rel_error")) for r in sel
                                            if core_finite(r.get("rel_error"))])])
    if name:
        files.append((name, "Pareto plot of the bond-break time error"))
        L.append("")
        L.append("![bond break](%s)" % name)
    L.append("")
    L.append("### not yet")
    L.append("")
    L.append("- surface error of PALS against LPS: the elastic-energy problem above includes `Pals` (its whole-body "
             "error is the surface effect; regression/README.md has the per-face/edge/corner table).")
    L.append("- Taylor bar (final length and face diameter against the FEM reference): not yet (needs "
             "correspondence and plasticity, issue 6).")
    return L


def core_finite(v):
    return isinstance(v, float) and not math.isnan(v) and not math.isinf(v)


# ---------------------------------------------------------------------------------------------
def section_f(res, outdir, cfg, files):
    rows = res["rows"]
    core.write_csv(os.path.join(outdir, "f_throughput.csv"), rows)
    files.append(("f_throughput.csv", "one row per throughput run (same columns as a_anchor.csv)"))
    st = res["stream"]
    L = ["## f. Throughput, memory and scaling (δ = 3.015 Δx, no output)", ""]
    L.append("Boxes of 22³, 46³%s points, %s Verlet steps (5 on the 100³ box) at dt = 5e-8 s, serial; the "
             "46³ boxes with Critical Stretch also on %d ranks. Fastest run per case (smallest internal-force time). "
             "Per core = rate / ranks; the Peridigm ratio divides by its 2.75e7 updates/s per core (LPS + "
             "Critical Stretch on 46³, REFERENCE.md; it is the only Peridigm figure, so the PMB and no-damage "
             "ratios are against it too)." % ("" if cfg.quick else ", 100³", 10, cfg.np))
    L.append("")
    L.append("| case | ranks | points | bonds | rate per core | / Peridigm | force (s) | search (s) | RSS (MB) | "
             "RSS / point (kB) | RSS / bond (B) | bytes/bond | others (CPUs) |")
    L.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    best = {}
    for (case, ranks), m, sel in core.best_per_case(rows, "force_s"):
        best[(case, ranks)] = m
        if not m:
            L.append("| %s | %d | failed: %s |" % (case, ranks, sel[0]["error"]))
            continue
        L.append("| %s | %d | %d | %d | %s | %sx | %s | %s | %s | %s | %s | %s | %s |" % (
            case, ranks, m["points"], m["bonds"], e(m["rate_per_rank"]), f(m["rate_per_rank"] / PERIDIGM_RATE, 2),
            f(m["force_s"], 3), f(m["neighbor_s"], 3), f(m["rss_mb"], 1), f(m["rss_mb"] * 1048.576 / m["points"], 2),
            f(m["rss_mb"] * 1048576.0 / m["bonds"], 1), f(m["bytes_per_bond"], 1), mark(m)))
    L.append("")
    for mat in ("LPS", "PMB"):
        a, b = best.get(("%s_cs_n46" % mat, 1)), best.get(("%s_cs_n46" % mat, cfg.np))
        if a and b:
            sp = a["force_s"] / b["force_s"]
            L.append("- strong scaling, %s + Critical Stretch, 46³: internal force %s s on 1 rank, %s s on %d: speed-up "
                     "**%s**, efficiency **%s%%** (time stepping: speed-up %s)." % (
                         mat, f(a["force_s"], 3), f(b["force_s"], 3), cfg.np, f(sp, 2), f(100 * sp / cfg.np, 0),
                         f(a["stepping_s"] / b["stepping_s"], 2)))
    L.append("")
    if "triad_GBps" in st:
        bw = st["triad_GBps"] * 1e9
        L.append("Machine: STREAM-like triad (bench/stream_triad.c, `%s %s`, one core, %d doubles per array, best "
                 "of 10): **%s GB/s**; measured FMA ceiling (64 independent multiply-add chains in registers): "
                 "**%s GFlop/s** per core. Bytes and flops per directed bond update are estimates from the kernels' "
                 "code (bench/README.md, f): without damage %g B (per-bond arrays streamed only) to %g B (the "
                 "neighbor's x, y, volume also missing the cache for every bond); with Critical Stretch %g to %g B; "
                 "LPS ≈ %g flops, PMB ≈ %g flops per update." % (
                     st.get("compiler"), st.get("flags"), st.get("triad_elements", 0), f(st["triad_GBps"], 1),
                     f(st.get("fma_GFlops", float("nan")), 1), throughput.BYTES[False][0], throughput.BYTES[False][1],
                     throughput.BYTES[True][0], throughput.BYTES[True][1], throughput.FLOPS["LPS"],
                     throughput.FLOPS["PMB"]))
        L.append("")
        L.append("| case (serial, largest box) | rate | bandwidth implied (GB/s), lower – upper | of triad | flop rate "
                 "(GFlop/s) | of FMA ceiling |")
        L.append("|---|---|---|---|---|---|")
        n = max(throughput.sizes(cfg.quick))
        for mat in ("LPS", "PMB"):
            for dmg in (False, True):
                m = best.get(("%s%s_n%d" % (mat, "_cs" if dmg else "", n), 1))
                if not m:
                    continue
                lo, hi = throughput.BYTES[dmg]
                rate = m["rate_per_rank"]
                fl = rate * throughput.FLOPS[mat]
                L.append("| %s%s, %d³ | %s | %s – %s | %s%% – %s%% | %s | %s%% |" % (
                    mat, " + CS" if dmg else "", n, e(rate), f(rate * lo / 1e9, 2), f(rate * hi / 1e9, 2),
                    f(100 * rate * lo / bw, 1), f(100 * rate * hi / bw, 1), f(fl / 1e9, 2),
                    f(100 * fl / (st.get("fma_GFlops", float("nan")) * 1e9), 1)))
        L.append("")
        L.append("The lower bound is what the kernel must stream from memory at the least; the upper bound assumes "
                 "no cache reuse of the neighbor's data at all. An upper-bound fraction near or above 100% would "
                 "mean that most gathers hit the cache. The flop fraction counts square roots and divisions as one "
                 "flop each, while the ceiling is made of multiply-adds only, so it cannot be reached by this "
                 "arithmetic; it says how far the kernel is from the machine's vector peak, not from its own.")
    else:
        L.append("Memory bandwidth: not measured (%s)." % st.get("error", "stream_triad did not run"))
    L.append("")
    labels, vals = [], []
    for (case, ranks), m in best.items():
        if m and ranks == 1:
            labels.append(case)
            vals.append(m["rate_per_rank"])
    name = plots.bars(outdir, "f_throughput.png", "bond updates/s per core (serial)", labels, vals, "updates/s per core",
                      ref=PERIDIGM_RATE, ref_label="Peridigm 1.5 (LPS + CS, 46³)")
    files.append((name, "bond-update rate per core of every throughput case"))
    L.append("![throughput](%s)" % name)
    return L


# ---------------------------------------------------------------------------------------------
def section_g(results, outdir, files):
    """Cost-growth plots from b and c (no runs of its own)."""
    L = ["## g. Cost growth plots (data of b and c)", ""]
    if "b" in results:
        rows = [m for _, m, _ in core.best_per_case(results["b"], "stepping_s") if m]
        pts = [r["points"] for r in rows]
        ser = []
        for key, label in (("time_per_step_s", "time per step (s)"), ("neighbor_s", "neighbor search (s)"),
                           ("rss_mb", "peak RSS (MB)")):
            s, r2 = loglog_slope(pts, [r[key] for r in rows])
            ser.append((label, pts, [r[key] for r in rows], s))
            L.append("- b, %s against points: slope **%s** (R² %s)" % (label, f(s, 3), f(r2, 4)))
        a0, b1, r2 = core.fit_line([r["bonds"] for r in rows], [r["rss_mb"] * 1048576.0 for r in rows])
        a1, b2, r2p = core.fit_line(pts, [r["rss_mb"] * 1048576.0 for r in rows])
        L.append("- b, memory: linear fits RSS = a + b·bonds: b = **%s bytes per bond** (a = %s MB, R² %s); RSS = a + "
                 "b·points: b = **%s bytes per point** (a = %s MB, R² %s)" % (
                     f(b1, 1), f(a0 / 1048576.0, 1), f(r2, 4), f(b2, 0), f(a1 / 1048576.0, 1), f(r2p, 4)))
        name = plots.loglog_fit(outdir, "g_points.png", "cost against points (δ = 3.015 Δx, serial)", ser,
                                "points", "time (s) / RSS (MB)")
        if name:
            files.append((name, "log-log cost against points with fitted slopes"))
            L.append("")
            L.append("![cost against points](%s)" % name)
        L.append("")
    if "c" in results:
        rows = [m for _, m, _ in core.best_per_case(results["c"], "stepping_s") if m]
        bonds = [r["bonds"] for r in rows]
        ser = []
        for key, label in (("time_per_step_s", "time per step (s)"), ("neighbor_s", "neighbor search (s)"),
                           ("rss_mb", "peak RSS (MB)")):
            s, r2 = loglog_slope(bonds, [r[key] for r in rows])
            ser.append((label, bonds, [r[key] for r in rows], s))
            L.append("- c, %s against bonds (δ/Δx = 2.015–4.015 on 31³): slope **%s** (R² %s)" % (label, f(s, 3), f(r2, 4)))
        a0, b1, r2 = core.fit_line(bonds, [r["rss_mb"] * 1048576.0 for r in rows])
        L.append("- c, memory: RSS = a + b·bonds at fixed points: b = **%s bytes per bond** (a = %s MB, R² %s)" % (
            f(b1, 1), f(a0 / 1048576.0, 1), f(r2, 4)))
        name = plots.loglog_fit(outdir, "g_horizon.png", "cost against bonds (δ/Δx = 2, 3, 4 on 31³, serial)", ser,
                                "directed bonds", "time (s) / RSS (MB)")
        if name:
            files.append((name, "log-log cost against bonds (horizon sweep) with fitted slopes"))
            L.append("")
            L.append("![cost against bonds](%s)" % name)
    L.append("")
    L.append("Peak RSS has a fixed base (MPI, Trilinos, the binary: the intercept a), so its log-log slope is "
             "below 1 on small boxes; the linear fits' b is the marginal cost.")
    return L


# ---------------------------------------------------------------------------------------------
def section_h(res, outdir, cfg, files):
    L = ["## h. Stability stress tests", ""]
    rows = []
    en = res["energy"]
    r = en["row"]
    ok = r["rc"] == 0 and core_finite(en.get("drift"))
    passed = ok and abs(en["drift"]) < stability.ENERGY_DRIFT_LIMIT
    L.append("- (i) energy balance, free 8³ LPS block, δ = 3.015 Δx, initial displacement (1e-4, 5e-5, −3e-5)·(x − "
             "centre) per axis, zero velocity, %d Verlet steps at kerf's stable estimate dt = %s s, KE + SE every 20 "
             "steps: %s — drift (mean of the last tenth − mean of the first tenth) / mean = **%s** (limit %g); max "
             "oscillation (max − min) / mean = %s; max |E − E(0)| / E(0) = %s; wall %s s%s." % (
                 en["steps"], e(en["stable"]), pass_fail(passed), e(en.get("drift", float("nan"))),
                 stability.ENERGY_DRIFT_LIMIT, e(en.get("oscillation", float("nan"))),
                 e(en.get("max_dev_from_e0", float("nan"))), f(float(r["wall_s"]), 1),
                 "" if ok else " (run failed: %s)" % r.get("error", "")))
    rows.append(dict(test="energy_balance", result="PASS" if passed else "FAIL", value=en.get("drift", ""),
                     limit=stability.ENERGY_DRIFT_LIMIT, wall_s=r["wall_s"], rc=r["rc"]))
    eh = res.get("energy_half")
    if eh:
        rh = eh["row"]
        okh = rh["rc"] == 0 and core_finite(eh.get("drift"))
        ph = okh and abs(eh["drift"]) < stability.ENERGY_DRIFT_LIMIT
        L.append("  - the same at half the time step (%s s, Safety Factor 0.5; information, not the test): %s — "
                 "drift **%s**, max oscillation %s, max |E − E(0)| / E(0) %s, wall %s s%s." % (
                     e(eh["stable"]), "passes" if ph else "fails", e(eh.get("drift", float("nan"))),
                     e(eh.get("oscillation", float("nan"))), e(eh.get("max_dev_from_e0", float("nan"))),
                     f(float(rh["wall_s"]), 1), "" if okh else " (run failed: %s)" % rh.get("error", "")))
        rows.append(dict(test="energy_balance_half_dt", result="PASS" if ph else "FAIL", value=eh.get("drift", ""),
                         limit=stability.ENERGY_DRIFT_LIMIT, wall_s=rh["wall_s"], rc=rh["rc"]))
    if "series" in en:
        name = plots.energy_series(outdir, "h_energy.png", "energy balance, free 8³ LPS block, %d steps" % en["steps"],
                                   *en["series"])
        files.append((name, "energy against time of the energy-balance test"))
    cr = res["critical"]
    c9, c11 = cr["checks"][0.9], cr["checks"][1.1]
    a11 = c11.get("analysis") or {}
    ok9 = c9["rc"] == 0
    ok11 = c11["rc"] == 3 and a11.get("blew_up_message") and a11.get("ncdump_ok") and not a11.get("nan_in_file")
    L.append("- (ii) critical time step, free 8³ LPS block with displacement noise (1e-7 m), %d steps per trial: "
             "bisection on Fixed dt between 0.5x and 4x kerf's Silling–Askari estimate %s s (%d trials, bracket %s) "
             "gives a critical dt of **%s s** (in [%s, %s]) = **%sx the estimate**. 0.9x critical: exit %s; 1.1x "
             "critical: exit %s, message: \"%s\"; output file %s, %s records, NaN/inf in it (ncdump): %s. %s" % (
                 cr["nsteps"], e(cr["sa"]), len(cr["trials"]), "ok" if cr["bracket_ok"] else "NOT bracketed: %s" % cr["trials"][:2],
                 e(cr["crit"], 4), e(cr["lo"], 4), e(cr["hi"], 4), f(cr["crit"] / cr["sa"], 3), c9["rc"], c11["rc"],
                 (a11.get("message") or "none"), "present" if a11.get("has_file") else "missing",
                 a11.get("records", "?"), "yes" if a11.get("nan_in_file") else "no", pass_fail(ok9 and ok11)))
    rows.append(dict(test="critical_dt", result="PASS" if ok9 and ok11 else "FAIL", value=cr["crit"],
                     limit=cr["sa"], wall_s="", rc="%s/%s" % (c9["rc"], c11["rc"])))
    imp = res.get("impact") or []
    held = [x["closing"] for x in imp if x["held"]]
    failed = [x["closing"] for x in imp if not x["held"]]
    first_fail = min(failed) if failed else None
    ok = bool(held) and (first_fail is None or first_fail > 250)
    L.append("- (iii) impact: two steel cubes (regression/contact/impact.yaml, contact radius 0.9 mm) closing at %s m/s; "
             "contact holds while no two points of different cubes come within %g mm and the centroids keep their order. "
             "Closest approach per speed: %s. Holds up to **%s m/s**%s; %s (PASS needs at least 250 m/s, five times the "
             "fastest shared example)." % (
                 ", ".join(str(x["closing"]) for x in imp), stability.IMPACT_GAP * 1e3,
                 ", ".join("%d m/s: %s mm%s" % (x["closing"], f(x.get("closest_m", float("nan")) * 1e3, 3),
                                                 "" if x["held"] else " (failed)") for x in imp),
                 max(held) if held else "none", ", fails at %d m/s" % first_fail if first_fail else "", pass_fail(ok)))
    rows.append(dict(test="impact", result="PASS" if ok else "FAIL", value=max(held) if held else "",
                     limit=250, wall_s="", rc=""))
    L.append("- (iv) large deformation with no inverted points: in j (the Taylor bar, its PASS/FAIL line there).")
    for (label, safety), nz in sorted(res["noise"].items(), key=lambda kv: (kv[0][0], -kv[0][1])):
        r = nz["row"]
        okn = r["rc"] == 0 and core_finite(nz.get("max_dev_from_e0"))
        p = okn and nz["max_dev_from_e0"] < stability.NOISE_LIMIT
        L.append("- (v) random perturbation growth, %s, free 10³ block, displacement noise ±1e-6 m per component "
                 "(a hash-like sin expression of x, y, z), %d steps at %g × kerf's estimate: %s — max |E − E(0)| / "
                 "E(0) = **%s** (limit %g), max E / E(0) = %s, drift %s, wall %s s%s." % (
                     label, nz["steps"], safety, pass_fail(p), e(nz.get("max_dev_from_e0", float("nan"))),
                     stability.NOISE_LIMIT, f(nz.get("e_max_over_e0", float("nan")), 4),
                     e(nz.get("drift", float("nan"))), f(float(r["wall_s"]), 1),
                     "" if okn else " (run failed: %s)" % r.get("error", "")))
        rows.append(dict(test="noise_%s_sf%g" % (label, safety), result="PASS" if p else "FAIL",
                         value=nz.get("max_dev_from_e0", ""), limit=stability.NOISE_LIMIT, wall_s=r["wall_s"],
                         rc=r["rc"]))
    L.append("")
    L.append("Bisection trials (dt, exit code): " + ", ".join("%s: %s" % (e(dt, 4), rc) for dt, rc in cr["trials"]))
    L.append("")
    if "series" in en:
        L.append("![energy balance](h_energy.png)")
    write_rows(os.path.join(outdir, "h_stability.csv"), rows, ["test", "result", "value", "limit", "wall_s", "rc"])
    files.append(("h_stability.csv", "one row per stability test: PASS/FAIL, the measured value and its limit"))
    return L


def pass_fail(ok):
    return "**PASS**" if ok else "**FAIL**"


# ---------------------------------------------------------------------------------------------
def section_i(res, outdir, cfg, files):
    rows = res["rows"]
    core.write_csv(os.path.join(outdir, "i_skip.csv"), rows)
    files.append(("i_skip.csv", "one row per skip-what-is-not-needed run"))
    L = ["## i. Skip what a scene does not need (46³ LPS box, 20 steps, serial)", ""]
    L.append("Fastest run per case (smallest time stepping); cost relative to plain.")
    L.append("")
    L.append("| case | stepping (s) | vs plain | force (s) | vs plain | wall (s) | vs plain | RSS (MB) | vs plain | "
             "bytes/bond | others (CPUs) |")
    L.append("|---|---|---|---|---|---|---|---|---|---|---|")
    picked = {c: m for (c, _), m, _ in core.best_per_case(rows, "stepping_s")}
    plain = picked.get("plain")
    for case, label, _ in skip.CASES:
        m = picked.get(case)
        if not m or not plain:
            L.append("| %s | failed |" % label)
            continue
        L.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            label, f(m["stepping_s"], 3), f(m["stepping_s"] / plain["stepping_s"], 3), f(m["force_s"], 3),
            f(m["force_s"] / plain["force_s"], 3), f(float(m["wall_s"]), 2), f(float(m["wall_s"]) / float(plain["wall_s"]), 3),
            f(m["rss_mb"], 1), f(m["rss_mb"] / plain["rss_mb"], 3), f(m["bytes_per_bond"], 1), mark(m)))
    L.append("")
    L.append("Timings on this shared 2-core VM vary by up to 1.5x between identical runs; differences of a few "
             "per cent here are within that noise.")
    return L


def section_j(res, outdir, cfg, files):
    rows = res["taylor"]
    with open(os.path.join(outdir, "j_taylor_bar.csv"), "w", newline="") as fh:
        keys = ["variant", "points", "bonds", "steps", "kerf_s", "wall_s", "length_mm", "length_err", "diameter_mm",
                "diameter_err", "released_points", "unstable", "rc"]
        w = csv.DictWriter(fh, fieldnames=keys, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: core.fmt_csv(r.get(k, "")) for k in keys})
    files.append(("j_taylor_bar.csv", "Taylor bar per resolution: run time, final length and face diameter errors"))
    L = ["## j. Correspondence: Taylor bar, large deformation, zero-energy modes", ""]
    L.append("Taylor bar (input_decks/taylor_bar, Johnson Cook Correspondence, Wu Ren stabilization, "
             "horizon 2.015 dx, serial); reference FEM: length 26.52-26.56 mm, face diameter 11.15-11.22 mm.")
    L.append("")
    L.append("| variant | points | steps | kerf run (s) | final length (mm) | error | face diameter (mm) | error | "
             "released points |")
    L.append("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        if not r.get("ok"):
            L.append("| %s | failed (exit %s) |" % (r["variant"], r.get("rc")))
            continue
        L.append("| %s | %d | %d | %s | %s | %+.1f%% | %s | %+.1f%% | %d |" % (
            r["variant"], r["points"], r["steps"], f(r["kerf_s"], 1), f(r["length_mm"], 3), 100 * r["length_err"],
            f(r["diameter_mm"], 3), 100 * r["diameter_err"], r["released_points"]))
    good = [r for r in rows if r.get("ok")]
    name = plots.pareto(outdir, "j_taylor_pareto.png", "Taylor bar: error against run time",
                        [("final length", [(r["kerf_s"], r["length_err"]) for r in good]),
                         ("face diameter", [(r["kerf_s"], r["diameter_err"]) for r in good])],
                        xlabel="kerf run time (s)")
    if name:
        files.append((name, "Taylor bar error against run time"))
        L += ["", "![Taylor bar Pareto](%s)" % name]
    finest = good[-1] if good else None
    if finest:
        ok = abs(finest["length_err"]) <= 0.02 and abs(finest["diameter_err"]) <= 0.05
        L += ["", "- Taylor bar, %s variant, length within 2%% and face diameter within 5%% of the reference: %s" % (
            finest["variant"], core_pass(ok))]
    deform_ok = bool(good) and all(r["released_points"] == 0 and not r["unstable"] for r in good)
    L.append("- large deformation (the Taylor bar's face: plastic strain above 1): no inverted or released point, no "
             "kinetic energy regained: %s" % core_pass(deform_ok))
    z = res["zero_energy"]
    L.append("- zero-energy modes (noisy free block: non-uniform deformation grows without stabilization, bounded "
             "with Wu Ren and Nonuniform Elastic): %s" % core_pass(z["rc"] == 0))
    L += ["", "```", z["text"], "```"]
    for c in res.get("cutting") or []:
        L += ["", "Orthogonal cutting (input_decks/orthogonal_cutting, %s variant, h = 0.10 mm): exit %d, %.0f s"
              % (c["variant"], c["rc"], c["wall_s"]), "", "```"] + \
             [line for line in c["text"].splitlines() if re.search(r"F[cf]|force|chip|error|check", line, re.I)][-12:] + ["```"]
    return L


def core_pass(ok):
    return "**PASS**" if ok else "**FAIL**"
