# Parallel consistency of the quasi-static solver: the two-block bar (LPS block glued to a PMB
# block, so both materials' tangents meet across the interface and the ranks' boundaries) clamped
# at its far end, pulled at the other by a prescribed displacement ramp and loaded by a body force
# that varies along it, in 3 load steps. Serial and parallel runs must agree to round-off (see
# two_block_bar_qs.comp): the converged residual is 1e-6 N against point forces of order 1-10 N.
Peridigm:
  Discretization:
    Type: "Text File"
    Input Mesh File: "two_block_bar.txt"
    Influence Function: "Parabolic Decay"
  Materials:
    Soft:
      Material Model: "Elastic"
      Density: 2700.0
      Young's Modulus: 70.0e9
      Poisson's Ratio: 0.3
    Stiff:
      Material Model: "Elastic Bond Based"
      Density: 7800.0
      Bulk Modulus: 160.0e9
  Blocks:
    Left:
      Block Names: "block_1"
      Material: "Soft"
      Horizon: 0.003015
    Right:
      Block Names: "block_3"
      Material: "Stiff"
      Horizon: "0.003015"
  Boundary Conditions:
    Pulled End Node Set: "pulled_end.txt"
    Far End Node Set: "40 80 120 160 200 240 280 320 360 400 440 480 520 560 600 640 680 720 760 800 840 880 920 960 1000 1040 1080 1120 1160 1200 1240 1280 1320 1360 1400 1440 "
    Pull:
      Type: "Prescribed Displacement"
      Node Set: "Pulled End Node Set"
      Coordinate: "x"
      Value: "-2.0e-6*t"
    Clamp X:
      Type: "Prescribed Displacement"
      Node Set: "Far End Node Set"
      Coordinate: "x"
      Value: "0.0"
    Clamp Y:
      Type: "Prescribed Displacement"
      Node Set: "Far End Node Set"
      Coordinate: "y"
      Value: "0.0"
    Clamp Z:
      Type: "Prescribed Displacement"
      Node Set: "Far End Node Set"
      Coordinate: "z"
      Value: "0.0"
    Sag:
      Type: "Body Force"
      Block: "block_3"
      Coordinate: "z"
      Value: "-1.0e7*x*t"
  Solver:
    Initial Time: 0.0
    Final Time: 1.0
    QuasiStatic:
      Number of Load Steps: 3
      Absolute Tolerance: 1.0e-6
      Maximum Solver Iterations: 10
  Output:
    Output Filename: "two_block_bar_qs"
    Output Variables:
      Displacement: true
      Velocity: true
      Force: true
      Dilatation: true
      Stored_Elastic_Energy: true
      Global_Strain_Energy: true
      Nonlinear_Solver_Iterations: true
