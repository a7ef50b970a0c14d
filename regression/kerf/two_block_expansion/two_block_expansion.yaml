# Two blocks of different materials (aluminium-like LPS glued to steel-like LPS) under the uniform
# expansion u = 0.0001 x. LPS's dilatation is exactly 3 eps at every point whatever its
# neighbors' material, so each point stores exactly 9/2 K eps^2 V with its own block's K:
# 3.1500000000e-06 J in block 1, 7.2000000000e-06 J in block 2 (regression/README.md).
Peridigm:
  Discretization:
    Type: "Text File"
    Input Mesh File: "two_blocks.txt"
  Materials:
    Aluminium:
      Material Model: "Elastic"
      Density: 2700.0
      Bulk Modulus: 70000000000.0
      Shear Modulus: 26.0e9
    Steel:
      Material Model: "Elastic"
      Density: 7800.0
      Bulk Modulus: 160000000000.0
      Shear Modulus: 79.3e9
  Blocks:
    Left:
      Block Names: "block_1"
      Material: "Aluminium"
      Horizon: 0.003015
    Right:
      Block Names: "block_2"
      Material: "Steel"
      Horizon: 0.003015
  Boundary Conditions:
    Expand X 1:
      Type: "Initial Displacement"
      Block: "block_1"
      Coordinate: "x"
      Value: "0.0001*x"
    Expand X 2:
      Type: "Initial Displacement"
      Block: "block_2"
      Coordinate: "x"
      Value: "0.0001*x"
    Expand Y 1:
      Type: "Initial Displacement"
      Block: "block_1"
      Coordinate: "y"
      Value: "0.0001*y"
    Expand Y 2:
      Type: "Initial Displacement"
      Block: "block_2"
      Coordinate: "y"
      Value: "0.0001*y"
    Expand Z 1:
      Type: "Initial Displacement"
      Block: "block_1"
      Coordinate: "z"
      Value: "0.0001*z"
    Expand Z 2:
      Type: "Initial Displacement"
      Block: "block_2"
      Coordinate: "z"
      Value: "0.0001*z"
  Solver:
    Initial Time: 0.0
    Final Time: 1.0e-9
    Verlet:
      Fixed dt: 1.0e-9
  Output:
    Output Filename: "two_block_expansion"
    Output Frequency: 1000
    Output Variables:
      Displacement: true
      Force_Density: true
      Dilatation: true
      Stored_Elastic_Energy: true
      Global_Strain_Energy: true
