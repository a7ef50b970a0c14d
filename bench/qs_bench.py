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

The growth study: a Krylov solve with a point-block-Jacobi preconditioner needs a number of
iterations that grows like the problem's diameter, n ~ N^(1/3), on an elliptic 3D problem, so a
load step should cost about N^(4/3) = N^1.33 (each iteration is O(bonds) = O(N)).
"""
import argparse
import math
import os
import re
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def deck(nx, ny, nz, steps, tangent, preconditioner="Jacobi"):
    left = " ".join(str(1 + j * nx + k * nx * ny) for k in range(nz) for j in range(ny))
    right = " ".join(str(nx + j * nx + k * nx * ny) for k in range(nz) for j in range(ny))

    def pd(name, node_set, coordinate, value):
        return f"""    <ParameterList name="{name}">
      <Parameter name="Type" type="string" value="Prescribed Displacement"/>
      <Parameter name="Node Set" type="string" value="{node_set}"/>
      <Parameter name="Coordinate" type="string" value="{coordinate}"/>
      <Parameter name="Value" type="string" value="{value}"/>
    </ParameterList>
"""

    bcs = "".join(pd("Clamp " + c, "Left Node Set", c, "0.0") for c in "xyz")
    bcs += pd("Pull x", "Right Node Set", "x", "0.0004*t")
    bcs += "".join(pd("Hold " + c, "Right Node Set", c, "0.0") for c in "yz")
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
    <Parameter name="Final Time" type="double" value="1.0"/>
    <ParameterList name="QuasiStatic">
      <Parameter name="Number of Load Steps" type="int" value="{steps}"/>
      <Parameter name="Maximum Solver Iterations" type="int" value="20"/>
      <Parameter name="Kerf Tangent" type="string" value="{tangent}"/>
      <Parameter name="Kerf Preconditioner" type="string" value="{preconditioner}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Output Filename" type="string" value="qs_bench"/>
    <ParameterList name="Output Variables">
      <Parameter name="Displacement" type="bool" value="true"/>
      <Parameter name="Nonlinear_Solver_Iterations" type="bool" value="true"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
"""


def run_case(kerf, size, steps, tangent, np_, preconditioner="Jacobi"):
    """Runs one box; returns (exit code, wall s, stderr lines of interest, figures dict)."""
    with tempfile.TemporaryDirectory() as work:
        path = os.path.join(work, "qs_bench.xml")
        with open(path, "w") as f:
            f.write(deck(*size, steps, tangent, preconditioner))
        cmd = [kerf, path]
        if np_ > 1:
            cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(np_)] + cmd
        start = time.monotonic()
        run = subprocess.run(cmd, cwd=work, capture_output=True, text=True)
        wall = time.monotonic() - start
    lines = [l for l in run.stderr.splitlines() if l.startswith("QuasiStatic:") or l.startswith("kerf: ") and "points" in l]
    figures = {}
    m = re.search(r"QuasiStatic: (\d+) load steps, (\d+) Newton iterations, (\d+) linear iterations", run.stderr)
    if m:
        figures = dict(steps=int(m.group(1)), newton=int(m.group(2)), linear=int(m.group(3)))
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
}


def growth(kerf, sizes, steps, tangent, np_, out, preconditioner="Jacobi"):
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
    print("\n".join(text))
    return 0 if len(good) == len(rows) else 1


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--size", nargs=3, type=int, default=[40, 10, 10], metavar=("NX", "NY", "NZ"))
    ap.add_argument("--steps", type=int, default=4)
    ap.add_argument("--tangent", choices=["Matrix-Free", "Assembled"], default="Matrix-Free")
    ap.add_argument("--preconditioner", choices=["Jacobi", "MueLu"], default="Jacobi",
                    help="Kerf Preconditioner (MueLu needs --tangent Assembled)")
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--growth", nargs="+", type=int, metavar="N", help="cubes of N^3 points: the cost growth study")
    ap.add_argument("--out", default=None, help="with --growth: folder for summary.md and qs_growth.csv")
    args = ap.parse_args()
    kerf = os.environ.get("KERF", os.path.join(HERE, "..", "build", "kerf"))
    if args.growth:
        return growth(kerf, args.growth, args.steps, args.tangent, args.np, args.out, args.preconditioner)
    rc, wall, lines, _ = run_case(kerf, args.size, args.steps, args.tangent, args.np, args.preconditioner)
    for line in lines:
        print(line)
    print(f"wall {wall:.2f} s, exit {rc}")
    return rc


if __name__ == "__main__":
    sys.exit(main())
