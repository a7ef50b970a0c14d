# A 13^3 box given the uniform expansion u = 0.0001 x: the stored energy of a point is
# 9/2 K eps^2 V = 5.8500000000e-06 J; exactly so at every point for LPS (its dilatation is
# exactly 3 eps), approached in the interior for PMB (regression/README.md).
Peridigm:
  Discretization:
    Type: "PdQuickGrid"
    NeighborhoodType: "Spherical"
    TensorProduct3DMeshGenerator:
      X Origin: -0.006500000000000001
      Y Origin: -0.006500000000000001
      Z Origin: -0.006500000000000001
      X Length: 0.013000000000000001
      Y Length: 0.013000000000000001
      Z Length: 0.013000000000000001
      Number Points X: 13
      Number Points Y: 13
      Number Points Z: 13
  Materials:
    Steel:
      Material Model: "Elastic Bond Based"
      Density: 7800.0
      Bulk Modulus: 130000000000.0
  Blocks:
    All:
      Block Names: "block_1"
      Material: "Steel"
      Horizon: 0.003015
  Boundary Conditions:
    Expand X:
      Type: "Initial Displacement"
      Block: "block_1"
      Coordinate: "x"
      Value: "0.0001*x"
    Expand Y:
      Type: "Initial Displacement"
      Block: "block_1"
      Coordinate: "y"
      Value: "0.0001*y"
    Expand Z:
      Type: "Initial Displacement"
      Block: "block_1"
      Coordinate: "z"
      Value: "0.0001*z"
  Solver:
    Initial Time: 0.0
    Final Time: 1.0e-9
    Verlet:
      Fixed dt: 1.0e-9
  Output:
    Output Filename: "expansion_pmb"
    Output Frequency: 1000
    Output Variables:
      Displacement: true
      Force_Density: true
      Stored_Elastic_Energy: true
      Global_Strain_Energy: true
