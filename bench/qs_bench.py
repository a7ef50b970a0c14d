#!/usr/bin/env python3
"""Time to solution of the QuasiStatic solver on a generated LPS box (README, "Performance").

A PdQuickGrid box of NX x NY x NZ cells of 1 mm (delta = 3.015 mm, spherical neighborhoods, steel),
clamped at x = min, pulled by 0.4 mm/s along x at x = max (y, z held there too), in STEPS load
steps over 1 s. Prints kerf's QuasiStatic summary and the wall time.

    bench/qs_bench.py                       # the 40 x 10 x 10 bar, matrix-free
    bench/qs_bench.py --size 30 30 30 --steps 2
    bench/qs_bench.py --tangent Assembled   # Peridigm's assembled sparsity
    KERF=/tmp/kerf-bench-build/kerf bench/qs_bench.py --np 2
"""
import argparse
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def deck(nx, ny, nz, steps, tangent):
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


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--size", nargs=3, type=int, default=[40, 10, 10], metavar=("NX", "NY", "NZ"))
    ap.add_argument("--steps", type=int, default=4)
    ap.add_argument("--tangent", choices=["Matrix-Free", "Assembled"], default="Matrix-Free")
    ap.add_argument("--np", type=int, default=1)
    args = ap.parse_args()
    kerf = os.environ.get("KERF", os.path.join(HERE, "..", "build", "kerf"))
    with tempfile.TemporaryDirectory() as work:
        path = os.path.join(work, "qs_bench.xml")
        with open(path, "w") as f:
            f.write(deck(*args.size, args.steps, args.tangent))
        cmd = [kerf, path]
        if args.np > 1:
            cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(args.np)] + cmd
        start = time.monotonic()
        run = subprocess.run(cmd, cwd=work, capture_output=True, text=True)
        wall = time.monotonic() - start
        for line in run.stderr.splitlines():
            if line.startswith("QuasiStatic:") or line.startswith("kerf: ") and "points" in line:
                print(line)
        print(f"wall {wall:.2f} s, exit {run.returncode}")
        return run.returncode


if __name__ == "__main__":
    sys.exit(main())
