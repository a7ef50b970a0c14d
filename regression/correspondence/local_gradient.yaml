# The mixed local/nonlocal gradient at essential boundaries (issue 6, point 4): the 8 x 8 x 24 mm
# correspondence column of compression.yaml, clamped at both ends (3 layers each) and compressed
# quasi-statically by 0.1 %. Equilibrium demands that every cross-section carry the reaction:
# the mean sigma_zz of each layer must equal F / A. run_local_gradient.sh runs it with Local
# Gradient false and true (LOCAL) and compares the worst layer's error.
Peridigm:
  Discretization:
    Type: "Text File"
    Input Mesh File: "column.txt"
  Materials:
    Steel:
      Material Model: "Elastic Correspondence"
      Density: 7800.0
      Bulk Modulus: 160.0e9
      Shear Modulus: 79.3e9
      Local Gradient: LOCAL
  Blocks:
    All:
      Block Names: "block_1 block_2 block_3"
      Material: "Steel"
      Horizon: 0.003015
  Boundary Conditions:
    Fixed bottom X:
      Type: "Prescribed Displacement"
      Block: "block_1"
      Coordinate: "x"
      Value: "0.0"
    Fixed bottom Y:
      Type: "Prescribed Displacement"
      Block: "block_1"
      Coordinate: "y"
      Value: "0.0"
    Fixed bottom Z:
      Type: "Prescribed Displacement"
      Block: "block_1"
      Coordinate: "z"
      Value: "0.0"
    Top X:
      Type: "Prescribed Displacement"
      Block: "block_3"
      Coordinate: "x"
      Value: "0.0"
    Top Y:
      Type: "Prescribed Displacement"
      Block: "block_3"
      Coordinate: "y"
      Value: "0.0"
    Top Z:
      Type: "Prescribed Displacement"
      Block: "block_3"
      Coordinate: "z"
      Value: "-0.018e-3*t"
  Solver:
    Initial Time: 0.0
    Final Time: 1.0
    QuasiStatic:
      Number of Load Steps: 1
      Absolute Tolerance: 1.0e-2
      Maximum Solver Iterations: 20
  Compute Class Parameters:
    Top reaction:
      Compute Class: "Block_Data"
      Calculation Type: "Sum"
      Block: "block_3"
      Variable: "Force"
      Output Label: "Top_Reaction"
  Output:
    Output Filename: "local_gradient"
    Output Frequency: 1
    Output Variables:
      Displacement: true
      Cauchy_Stress: true
      Top_Reaction: true
