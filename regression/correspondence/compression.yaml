# Compression of a 24 x 8 x 8 mm steel block between a fixed bottom (its first 3 layers) and a top
# (last 3 layers) pushed down by 0.25 mm over 20 us, with the correspondence model under the
# stabilization STABILIZATION (hourglass_picture.py runs each option and draws the field).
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
      Stabilization Type: "STABILIZATION"
      Hourglass Coefficient: COEFFICIENT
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
      Value: "-0.25e-3*t/2.0e-5"
  Solver:
    Initial Time: 0.0
    Final Time: 2.0e-5
    Verlet:
      Safety Factor: 0.8
  Compute Class Parameters:
    Nonuniform:
      Compute Class: "Block_Data"
      Calculation Type: "Sum"
      Block: "block_2"
      Variable: "Nonuniform_Deformation"
      Output Label: "Total_Nonuniform_Deformation"
  Output:
    Output Filename: "compression"
    Output Frequency: 50
    Output Variables:
      Displacement: true
      Cauchy_Stress: true
      Total_Nonuniform_Deformation: true
