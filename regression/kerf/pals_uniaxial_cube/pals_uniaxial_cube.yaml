# A 12^3 cube (dx = 1 mm, delta = 3.015 dx) in uniaxial strain u = 1e-4 x: with PALS every
# point, the faces, edges and corners included, stores the local energy density
# (K + 4G/3) eps^2 / 2 = 1170 J/m^3 (the check allows 1%; measured: regression/README.md). LPS on
# the same cube is off by up to 30% at faces and edges (tests/pals_test.cpp prints its table).
Peridigm:
  Discretization:
    Type: "PdQuickGrid"
    NeighborhoodType: "Spherical"
    TensorProduct3DMeshGenerator:
      X Origin: 0.0
      Y Origin: 0.0
      Z Origin: 0.0
      X Length: 0.012
      Y Length: 0.012
      Z Length: 0.012
      Number Points X: 12
      Number Points Y: 12
      Number Points Z: 12
  Materials:
    Steel:
      Material Model: "Pals"
      Density: 7800.0
      Bulk Modulus: 130.0e9
      Shear Modulus: 78.0e9
  Blocks:
    All:
      Block Names: "block_1"
      Material: "Steel"
      Horizon: 0.003015
  Boundary Conditions:
    Stretch X:
      Type: "Initial Displacement"
      Block: "block_1"
      Coordinate: "x"
      Value: "1.0e-4*x"
  Solver:
    Initial Time: 0.0
    Final Time: 1.0e-9
    Verlet:
      Fixed dt: 1.0e-9
  Output:
    Output Filename: "pals_uniaxial_cube"
    Output Frequency: 1000
    Output Variables:
      Displacement: true
      Force_Density: true
      Dilatation: true
      Weighted_Volume: true
      Stored_Elastic_Energy_Density: true
      Stored_Elastic_Energy: true
      Global_Strain_Energy: true
