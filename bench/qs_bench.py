#!/usr/bin/env python3
"""Time to solution of the QuasiStatic solver on a generated LPS box (README, "Performance").

A PdQuickGrid box of NX x NY x NZ cells of 1 mm (delta = 3.015 mm, spherical neighborhoods, steel),
clamped at x = min, pulled by 0.4 mm/s along x at x = max (y, z held there too), in STEPS load
steps over 1 s. Prints kerf's QuasiStatic summary and the wall time.

    bench/qs_bench.py                       # the 40 x 10 x 10 bar, matrix-free
    bench/qs_bench.py --size 30 30 30 --steps 2
    bench/qs_bench.py --tangent Assembled   # Peridigm's assembled sparsity
    KERF=/tmp/kerf-bench-build/kerf bench/qs_bench.py --np 2
    bench/qs_bench.py --growth 22 30 38 46 --steps 1 --out bench/results/qs_growth
                                            # cubes of n^3 points: time, Newton and linear
                                            # iterations against points, with the fitted slope
    bench/qs_bench.py --growth 10 13 16 --steps 1 --tangent Assembled --preconditioner MueLu \
        --out bench/results/qs_growth_muelu # the same with MueLu on the assembled tangent
                                            # (assembly and solve times apart)
    bench/qs_bench.py --growth 10 16 22 30 38 46 --steps 1 --preconditioner MueLu \
        --out bench/results/qs_growth_multigrid # MueLu on the matrix-free tangent (bond springs)
    bench/qs_bench.py --growth 10 16 --steps 1 --preconditioner MueLu --max-iteration-slope 0.15
                                            # the suite's check: CG iterations bounded
    bench/qs_bench.py --dynamic-relaxation 10 13 16 --out bench/results/dynamic_relaxation
                                            # cubes held at the final pull: QuasiStatic against
                                            # damped Verlet (Numerical Damping) run until its
                                            # residual reaches QuasiStatic's

The growth study: a Krylov solve with a point-block-Jacobi preconditioner needs a number of
iterations that grows like the problem's diameter, n ~ N^(1/3), on an elliptic 3D problem, so a
load step should cost about N^(4/3) = N^1.33 (each iteration is O(bonds) = O(N)).
"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


PULL = 0.0004  # m: the x displacement of the x = max face at the final time (1 s)


def qs_solver(steps, tangent, preconditioner):
    return f"""    <Parameter name="Final Time" type="double" value="1.0"/>
    <ParameterList name="QuasiStatic">
      <Parameter name="Number of Load Steps" type="int" value="{steps}"/>
      <Parameter name="Maximum Solver Iterations" type="int" value="20"/>
      <Parameter name="Kerf Tangent" type="string" value="{tangent}"/>
      <Parameter name="Kerf Preconditioner" type="string" value="{preconditioner}"/>
    </ParameterList>
"""


def deck(nx, ny, nz, steps, tangent, preconditioner="Jacobi", solver=None, pull=None, frequency=1,
         variables=("Displacement", "Nonlinear_Solver_Iterations")):
    """The box deck; by default the QuasiStatic pull. `solver`: the Solver list's contents after
    Initial Time instead; `pull`: the x = max face's x displacement expression (default PULL*t)."""
    if solver is None:
        solver = qs_solver(steps, tangent, preconditioner)
    if pull is None:
        pull = "%r*t" % PULL
    left = " ".join(str(1 + j * nx + k * nx * ny) for k in range(nz) for j in range(ny))
    right = " ".join(str(nx + j * nx + k * nx * ny) for k in range(nz) for j in range(ny))

    def pd(name, node_set, coordinate, value):
        return f"""    <ParameterList name="{name}">
      <Parameter name="Type" type="string" value="Prescribed Displacement"/>
      <Parameter name="Node Set" type="string" value="{node_set}"/>
      <Parameter name="Coordinate" type="string" value="{coordinate}"/>
      <Parameter name="Value" type="string" value="{value.replace('<', '&lt;').replace('>', '&gt;')}"/>
    </ParameterList>
"""

    bcs = "".join(pd("Clamp " + c, "Left Node Set", c, "0.0") for c in "xyz")
    bcs += pd("Pull x", "Right Node Set", "x", pull)
    bcs += "".join(pd("Hold " + c, "Right Node Set", c, "0.0") for c in "yz")
    outputs = "".join('      <Parameter name="%s" type="bool" value="true"/>\n' % v for v in variables)
    return f"""<ParameterList>
  <ParameterList name="Discretization">
    <Parameter name="Type" type="string" value="PdQuickGrid"/>
    <Parameter name="NeighborhoodType" type="string" value="Spherical"/>
    <ParameterList name="TensorProduct3DMeshGenerator">
      <Parameter name="Type" type="string" value="PdQuickGrid"/>
      <Parameter name="X Origin" type="double" value="0.0"/>
      <Parameter name="Y Origin" type="double" value="0.0"/>
      <Parameter name="Z Origin" type="double" value="0.0"/>
      <Parameter name="X Length" type="double" value="{nx * 1e-3}"/>
      <Parameter name="Y Length" type="double" value="{ny * 1e-3}"/>
      <Parameter name="Z Length" type="double" value="{nz * 1e-3}"/>
      <Parameter name="Number Points X" type="int" value="{nx}"/>
      <Parameter name="Number Points Y" type="int" value="{ny}"/>
      <Parameter name="Number Points Z" type="int" value="{nz}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Materials">
    <ParameterList name="steel">
      <Parameter name="Material Model" type="string" value="Elastic"/>
      <Parameter name="Density" type="double" value="7800.0"/>
      <Parameter name="Bulk Modulus" type="double" value="130.0e9"/>
      <Parameter name="Shear Modulus" type="double" value="78.0e9"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Blocks">
    <ParameterList name="all">
      <Parameter name="Block Names" type="string" value="block_1"/>
      <Parameter name="Material" type="string" value="steel"/>
      <Parameter name="Horizon" type="double" value="0.003015"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <Parameter name="Left Node Set" type="string" value="{left}"/>
    <Parameter name="Right Node Set" type="string" value="{right}"/>
{bcs}  </ParameterList>
  <ParameterList name="Solver">
    <Parameter name="Initial Time" type="double" value="0.0"/>
{solver}  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Output Filename" type="string" value="qs_bench"/>
    <Parameter name="Output Frequency" type="int" value="{frequency}"/>
    <ParameterList name="Output Variables">
{outputs}    </ParameterList>
  </ParameterList>
</ParameterList>
"""


def run_case(kerf, size, steps, tangent, np_, preconditioner="Jacobi", keep=None, **deck_args):
    """Runs one box; returns (exit code, wall s, stderr lines of interest, figures dict). With
    `keep`, the output file qs_bench.e is copied to that path."""
    with tempfile.TemporaryDirectory() as work:
        path = os.path.join(work, "qs_bench.xml")
        with open(path, "w") as f:
            f.write(deck(*size, steps, tangent, preconditioner, **deck_args))
        cmd = [kerf, path]
        if np_ > 1:
            cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(np_)] + cmd
        start = time.monotonic()
        run = subprocess.run(cmd, cwd=work, capture_output=True, text=True)
        wall = time.monotonic() - start
        if keep and os.path.exists(os.path.join(work, "qs_bench.e")):
            shutil.copyfile(os.path.join(work, "qs_bench.e"), keep)
    lines = [l for l in run.stderr.splitlines() if l.startswith("QuasiStatic:") or l.startswith("kerf: ") and "points" in l]
    figures = {}
    m = re.search(r"QuasiStatic: (\d+) load steps, (\d+) Newton iterations, (\d+) linear iterations", run.stderr)
    if m:
        figures = dict(steps=int(m.group(1)), newton=int(m.group(2)), linear=int(m.group(3)))
    m = re.findall(r"load step \d+, t = \S+: .*residual (\S+) \(tolerance (\S+)\)", run.stderr)
    if m:
        figures["residual"], figures["tolerance"] = float(m[-1][0]), float(m[-1][1])
    m = re.search(r"Verlet: dt = (\S+) s \(stable estimate (\S+) s\)", run.stderr)
    if m:
        figures["dt"], figures["stable_dt"] = float(m.group(1)), float(m.group(2))
    if run.returncode != 0:
        figures["stderr"] = run.stderr[-2000:]
    m = re.search(r"time stepping ([\d.]+) s", run.stderr)
    if m:
        figures["stepping_s"] = float(m.group(1))
    m = re.search(r"stiffness assembly ([\d.]+) s, linear solves ([\d.]+) s", run.stderr)
    if m:
        figures["assembly_s"], figures["solve_s"] = float(m.group(1)), float(m.group(2))
    return run.returncode, wall, lines, figures


PRECONDITIONERS = {
    ("Matrix-Free", "Jacobi"): "the 3 x 3 block-Jacobi preconditioner",
    ("Assembled", "Jacobi"): "Ifpack2's point Jacobi",
    ("Assembled", "MueLu"): "MueLu (smoothed aggregation, through Stratimikos)",
    ("Matrix-Free", "MueLu"): "MueLu (smoothed aggregation with rigid-body modes) on the bonds' spring stiffness",
}


def growth(kerf, sizes, steps, tangent, np_, out, preconditioner="Jacobi", max_iteration_slope=None):
    rows = []
    for n in sizes:
        rc, wall, _, fig = run_case(kerf, (n, n, n), steps, tangent, np_, preconditioner)
        rows.append(dict(n=n, points=n ** 3, rc=rc, wall_s=wall, **fig))
        print("n = %d: %d points, exit %d, stepping %.2f s (assembly %s s, solves %s s), Newton %s, linear %s" % (
            n, n ** 3, rc, fig.get("stepping_s", float("nan")), fig.get("assembly_s"), fig.get("solve_s"), fig.get("newton"),
            fig.get("linear")))
    good = [r for r in rows if r["rc"] == 0 and "stepping_s" in r]

    def slope(key):
        xs = [math.log(r["points"]) for r in good]
        ys = [math.log(r[key]) for r in good]
        mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
        return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)

    text = ["# QuasiStatic cost growth (bench/qs_bench.py --growth)", "",
            "Cubes of n^3 LPS points (1 mm, delta = 3.015 mm), clamped at x = min, pulled at x = max, "
            "%d load step(s), %s tangent, %d rank(s), Belos CG preconditioned by %s; kerf %s." % (
                steps, tangent, np_, PRECONDITIONERS[(tangent, preconditioner)], kerf), "",
            "| n | points | time stepping (s) | stiffness assembly (s) | linear solves (s) | Newton iterations | linear iterations | wall (s) |",
            "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        text.append("| %d | %d | %s | %s | %s | %s | %s | %.2f |" % (
            r["n"], r["points"], "%.2f" % r["stepping_s"] if "stepping_s" in r else "failed", r.get("assembly_s", "-"),
            r.get("solve_s", "-"), r.get("newton", "-"), r.get("linear", "-"), r["wall_s"]))
    if len(good) >= 2:
        text += ["", "- slope of log(time stepping) against log(points): **%.2f** (expected about 1.33 with a point "
                     "preconditioner: iterations ~ N^(1/3), each O(N); about 1 with multigrid: iterations bounded)" % slope("stepping_s"),
                 "- slope of log(linear iterations) against log(points): **%.2f** (expected about 0.33, or 0)" % slope("linear")]
        for key, what in (("assembly_s", "stiffness assembly"), ("solve_s", "linear solves")):
            if all(r.get(key, 0) > 0 for r in good):
                text.append("- slope of log(%s) against log(points): **%.2f**" % (what, slope(key)))
    if out:
        os.makedirs(out, exist_ok=True)
        with open(os.path.join(out, "summary.md"), "w") as f:
            f.write("\n".join(text) + "\n")
        with open(os.path.join(out, "qs_growth.csv"), "w") as f:
            f.write("n,points,rc,stepping_s,assembly_s,solve_s,newton,linear,wall_s\n")
            for r in rows:
                f.write("%d,%d,%d,%s,%s,%s,%s,%s,%.3f\n" % (
                    r["n"], r["points"], r["rc"], r.get("stepping_s", ""), r.get("assembly_s", ""), r.get("solve_s", ""),
                    r.get("newton", ""), r.get("linear", ""), r["wall_s"]))
    if len(good) >= 2:
        for r in good:
            r["per_newton"] = r["linear"] / r["newton"]
        text.append("- slope of log(linear iterations per Newton iteration) against log(points): **%.2f**" % slope("per_newton"))
    print("\n".join(text))
    if len(good) != len(rows):
        return 1
    if max_iteration_slope is not None:
        # Iteration counts are deterministic (unlike times): the check a test can make.
        if len(good) < 2 or not slope("per_newton") <= max_iteration_slope:
            print("FAILED: linear iterations per Newton iteration grow faster than N^%.2f" % max_iteration_slope)
            return 1
        print("PASSED: linear iterations per Newton iteration grow as N^%.2f (at most N^%.2f)" % (slope("per_newton"), max_iteration_slope))
    return 0


# --- Explicit dynamic relaxation against QuasiStatic ------------------------------------------------

YOUNG = 9 * 130.0e9 * 78.0e9 / (3 * 130.0e9 + 78.0e9)  # Pa, from the deck's K and G
BAR_SPEED = math.sqrt(YOUNG / 7800.0)  # m/s


def verlet_solver(final_time, damping):
    return f"""    <Parameter name="Final Time" type="double" value="{final_time!r}"/>
    <ParameterList name="Verlet">
      <Parameter name="Numerical Damping" type="double" value="{damping!r}"/>
    </ParameterList>
"""


# The x = max face jumps to its final displacement in the first step and is held there.
HELD_PULL = "if(t < 1.0e-30){value = 0.0;} else{value = %r;}" % PULL


def residual_trace(path, n):
    """Peridigm's |r|_2 + 20 |r|_inf of r = V f (Kerf's Force) over the free points (every point
    but the clamped and the pulled face), per record; and the record times."""
    sys.path.insert(0, HERE)
    from kerf_bench.exodus import Exodus
    ex = Exodus(path)
    get = ex.nodal if "ForceX" in ex.nod else ex.element
    f = [get("Force" + c) for c in "XYZ"]
    free = [i for i, x in enumerate(ex.x) if 1.0e-3 < x < (n - 1) * 1.0e-3]
    out = []
    for r in range(len(ex.times)):
        l2 = inf = 0.0
        for comp in f:
            row = comp[r]
            for i in free:
                v = row[i]
                l2 += v * v
                inf = max(inf, abs(v))
        out.append(math.sqrt(l2) + 20.0 * inf)
    return ex.times, out


def displacement_error(path, reference):
    """max over points of |u - u_ref| / max |u_ref|, at the last record of each file."""
    sys.path.insert(0, HERE)
    from kerf_bench.exodus import Exodus
    a, b = Exodus(path), Exodus(reference)
    ua = [a.nodal("Displacement" + c)[-1] for c in "XYZ"]
    ub = [b.nodal("Displacement" + c)[-1] for c in "XYZ"]
    npts = len(ua[0])
    worst = max(math.sqrt(sum((ua[k][i] - ub[k][i]) ** 2 for k in range(3))) for i in range(npts))
    scale = max(math.sqrt(sum(ub[k][i] ** 2 for k in range(3))) for i in range(npts))
    return worst / scale


def machine_note(kerf):
    def sh(cmd):
        try:
            return subprocess.run(cmd, shell=True, capture_output=True, text=True, cwd=HERE).stdout.strip()
        except OSError:
            return "?"
    cpu = sh("grep -m1 'model name' /proc/cpuinfo | cut -d: -f2").strip()
    return ("%s, %s cores (`nproc`), %s; commit %s%s; kerf %s" % (
        sh("uname -srm"), sh("nproc"), cpu, sh("git rev-parse --short HEAD"),
        " + uncommitted changes" if sh("git status --porcelain -- ../src ../bench") else "", kerf))


def dynamic_relaxation(kerf, sizes, np_, out, factors):
    rows = []
    for n in sizes:
        with tempfile.TemporaryDirectory() as keep:
            qs_e = os.path.join(keep, "qs.e")
            rc, wall, _, qs = run_case(kerf, (n, n, n), 1, "Matrix-Free", np_, keep=qs_e)
            if rc != 0 or "residual" not in qs:
                print("n = %d: QuasiStatic failed (exit %d)\n%s" % (n, rc, qs.get("stderr", "")))
                rows.append(dict(n=n, failed="QuasiStatic"))
                continue
            qs["wall_s"] = wall
            # The stable time step, from a run of no steps.
            _, _, _, probe = run_case(kerf, (n, n, n), 1, "Matrix-Free", np_, solver=verlet_solver(1.0e-15, 0.0),
                                      pull=HELD_PULL, variables=("Displacement",))
            dt = probe["dt"]
            length = (n - 1) * 1.0e-3  # between the clamped and the pulled layer of points
            omega1 = math.pi * BAR_SPEED / length  # lowest axial mode, fixed-fixed bar
            for factor in factors:
                c = factor * 2.0 * omega1  # critical damping of that mode times `factor`
                eta = -math.expm1(-c * dt)  # the velocity fraction removed per step
                # Long enough for the slowest decay of the omega_1 mode (c/2 when underdamped, the slow root
                # c/2 - sqrt(c^2/4 - omega_1^2) when overdamped) to fall by e^-80.
                rate = c / 2.0 - math.sqrt(max(0.0, c * c / 4.0 - omega1 * omega1))
                nmax = int(math.ceil(80.0 / rate / dt))
                freq = max(1, nmax // 300)
                trace_e = os.path.join(keep, "trace.e")
                rc, wall, _, tr = run_case(kerf, (n, n, n), 1, "Matrix-Free", np_, keep=trace_e,
                                           solver=verlet_solver((nmax + 0.5) * dt, eta), pull=HELD_PULL,
                                           frequency=freq, variables=("Force",))
                row = dict(n=n, points=n ** 3, qs_residual=qs["residual"], qs_tolerance=qs["tolerance"],
                           qs_stepping_s=qs["stepping_s"], qs_wall_s=qs["wall_s"], qs_newton=qs["newton"],
                           qs_linear=qs["linear"], dt=dt, omega1=omega1, factor=factor, c=c, eta=eta, nmax=nmax,
                           freq=freq)
                if rc != 0:
                    print("n = %d: the Verlet trace run failed (exit %d)\n%s" % (n, rc, tr.get("stderr", "")))
                    row["failed"] = "Verlet"
                    rows.append(row)
                    continue
                times, res = residual_trace(trace_e, n)
                row["min_residual"] = min(res[1:])  # record 0: the initial state, no force yet
                for key, target in (("tol", qs["tolerance"]), ("res", qs["residual"])):
                    hit = next((k for k, r in enumerate(res) if r <= target and k > 0), None)
                    if hit is None:
                        continue
                    steps = hit * freq
                    dr_e = os.path.join(keep, "dr.e")
                    rc, wall, _, fig = run_case(kerf, (n, n, n), 1, "Matrix-Free", np_, keep=dr_e,
                                                solver=verlet_solver((steps + 0.5) * dt, eta), pull=HELD_PULL,
                                                frequency=steps, variables=("Displacement",))
                    if rc != 0:
                        continue
                    row["%s_steps" % key] = steps
                    row["%s_stepping_s" % key] = fig["stepping_s"]
                    row["%s_wall_s" % key] = wall
                    row["%s_ratio" % key] = fig["stepping_s"] / qs["stepping_s"]
                    row["%s_u_error" % key] = displacement_error(dr_e, qs_e)
                row["trace"] = list(zip(times, res))
                rows.append(row)
                print("n = %d, c = %.3g x 2 omega1: QS %.3f s (residual %.3e, tolerance %.3e); DR dt %.3e s, eta %.4f, "
                      "to the tolerance %s steps %s s, to the residual %s steps %s s; lowest residual %.3e" % (
                          n, factor, qs["stepping_s"], qs["residual"], qs["tolerance"], dt, eta, row.get("tol_steps"),
                          row.get("tol_stepping_s"), row.get("res_steps"), row.get("res_stepping_s"),
                          row["min_residual"]))
    write_dr(rows, kerf, out, np_)
    return 0 if all("failed" not in r for r in rows) else 1


def write_dr(rows, kerf, out, np_):
    def f(v, spec="%.3g"):
        return "-" if v is None else spec % v
    text = ["# Explicit dynamic relaxation against QuasiStatic (bench/qs_bench.py --dynamic-relaxation)", "",
            "Machine: %s. %d rank(s). Timings are Kerf's `time stepping` (setup excluded), one run each, on a "
            "2-core VM shared with other work: noisy, easily by 1.5x." % (machine_note(kerf), np_), "",
            "Problem: the QS bench's cube of n^3 LPS points (1 mm, delta = 3.015 mm, steel), clamped at x = min, the "
            "x = max face displaced by %g mm along x (y, z held). QuasiStatic: one load step, matrix-free tangent, "
            "block-Jacobi CG (the defaults), relative tolerance 1e-6. Dynamic relaxation: Verlet at the stable "
            "estimate, the face jumping to its final displacement in the first step and held, with `Numerical "
            "Damping` eta = 1 - exp(-c dt), i.e. mass-proportional damping c (1/s); c = factor x 2 omega_1, "
            "omega_1 = pi c_bar / L the lowest axial mode of a fixed-fixed bar, c_bar = sqrt(E/rho) = %.0f m/s, "
            "L = (n - 1) mm between the clamped and the pulled layer of points (factor 1: critical damping of "
            "that mode)." % (PULL * 1e3, BAR_SPEED), "",
            "Residual: Peridigm's |r|_2 + 20 |r|_inf that QuasiStatic reports, r = V f over the free points, "
            "computed from Kerf's `Force` output of a trace run (one record every `freq` steps, so the step counts "
            "are resolved to `freq`); the timed runs are rerun to exactly that step count with output at the end "
            "only. `u error`: max |u_DR - u_QS| / max |u_QS| at the end of the timed run.", "",
            "| n | points | QS time (s) | QS Newton / linear it. | QS final residual | QS tolerance | dt (s) | "
            "factor | eta | DR steps to QS tolerance | time (s) | ratio DR/QS | u error | DR steps to QS residual "
            "| time (s) | ratio DR/QS | u error | lowest DR residual |",
            "|" + "---|" * 18]
    for r in rows:
        if "qs_stepping_s" not in r:
            text.append("| %d | %d | failed: %s |" % (r["n"], r["n"] ** 3, r.get("failed")))
            continue
        text.append("| %d | %d | %.3f | %d / %d | %.3e | %.3e | %.3e | %g | %.4f | %s | %s | %s | %s | %s | %s | %s | %s "
                    "| %s |" % (
                        r["n"], r["points"], r["qs_stepping_s"], r["qs_newton"], r["qs_linear"], r["qs_residual"],
                        r["qs_tolerance"], r["dt"], r["factor"], r["eta"], f(r.get("tol_steps"), "%d"),
                        f(r.get("tol_stepping_s"), "%.3f"), f(r.get("tol_ratio"), "%.1f"), f(r.get("tol_u_error"), "%.1e"),
                        f(r.get("res_steps"), "%d") if r.get("res_steps") else "not reached in %d" % r["nmax"],
                        f(r.get("res_stepping_s"), "%.3f"), f(r.get("res_ratio"), "%.1f"), f(r.get("res_u_error"), "%.1e"),
                        f(r.get("min_residual"), "%.2e")))
    print("\n".join(text))
    if not out:
        return
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "summary.md"), "w") as fh:
        fh.write("\n".join(text) + "\n")
    keys = ["n", "points", "qs_stepping_s", "qs_wall_s", "qs_newton", "qs_linear", "qs_residual", "qs_tolerance", "dt",
            "omega1", "factor", "c", "eta", "nmax", "freq", "tol_steps", "tol_stepping_s", "tol_wall_s", "tol_ratio",
            "tol_u_error", "res_steps", "res_stepping_s", "res_wall_s", "res_ratio", "res_u_error", "min_residual"]
    with open(os.path.join(out, "dynamic_relaxation.csv"), "w") as fh:
        fh.write(",".join(keys) + "\n")
        for r in rows:
            fh.write(",".join("" if r.get(k) is None else str(r.get(k)) for k in keys) + "\n")
    with open(os.path.join(out, "residual_traces.csv"), "w") as fh:
        fh.write("n,factor,time_s,residual\n")
        for r in rows:
            for t, v in r.get("trace", []):
                fh.write("%d,%g,%.9e,%.6e\n" % (r["n"], r["factor"], t, v))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--size", nargs=3, type=int, default=[40, 10, 10], metavar=("NX", "NY", "NZ"))
    ap.add_argument("--steps", type=int, default=4)
    ap.add_argument("--tangent", choices=["Matrix-Free", "Assembled"], default="Matrix-Free")
    ap.add_argument("--preconditioner", choices=["Jacobi", "MueLu"], default="Jacobi",
                    help="Kerf Preconditioner")
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--growth", nargs="+", type=int, metavar="N", help="cubes of N^3 points: the cost growth study")
    ap.add_argument("--out", default=None, help="with --growth or --dynamic-relaxation: folder for summary.md and CSV")
    ap.add_argument("--max-iteration-slope", type=float, default=None, metavar="S",
                    help="with --growth: exit 1 unless the linear iterations per Newton iteration grow at most as N^S")
    ap.add_argument("--dynamic-relaxation", nargs="+", type=int, metavar="N",
                    help="cubes of N^3 points: QuasiStatic against explicit dynamic relaxation to the same residual")
    ap.add_argument("--damping-factors", nargs="+", type=float, default=[1.0], metavar="F",
                    help="with --dynamic-relaxation: c = F x 2 omega_1 (1 = critical for the lowest axial mode)")
    args = ap.parse_args()
    kerf = os.environ.get("KERF", os.path.join(HERE, "..", "build", "kerf"))
    if args.dynamic_relaxation:
        return dynamic_relaxation(kerf, args.dynamic_relaxation, args.np, args.out, args.damping_factors)
    if args.growth:
        return growth(kerf, args.growth, args.steps, args.tangent, args.np, args.out, args.preconditioner,
                      args.max_iteration_slope)
    rc, wall, lines, _ = run_case(kerf, args.size, args.steps, args.tangent, args.np, args.preconditioner)
    for line in lines:
        print(line)
    print(f"wall {wall:.2f} s, exit {rc}")
    return rc


if __name__ == "__main__":
    sys.exit(main())
