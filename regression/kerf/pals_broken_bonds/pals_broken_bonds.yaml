# The cube of pals_uniaxial_cube in uniaxial strain u = 1.2e-3 x with Critical Stretch 1e-3: at
# the first force evaluation every bond within about 24 degrees of x (stretch about 1.2e-3 cos^2
# of its angle to x) breaks, 4-13% of each point's bonds. PALS recomputes each damaged point's
# Lagrange multipliers from its surviving bonds, so every point still stores the local energy
# density of the affine deformation, (K + 4G/3) eps^2 / 2 = 168480 J/m^3 (check: 1%; measured:
# regression/README.md). At 2e-3 (every bond within 45 degrees broken) the recomputed
# multipliers would make sigma negative on some bonds, and the points keep their intact ones
# (materials/pals/pals_kernels.hpp; regression/kerf/pals_broken_bonds_dynamics).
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
  Damage Models:
    Brittle:
      Damage Model: "Critical Stretch"
      Critical Stretch: 1.0e-3
  Blocks:
    All:
      Block Names: "block_1"
      Material: "Steel"
      Damage Model: "Brittle"
      Horizon: 0.003015
  Boundary Conditions:
    Stretch X:
      Type: "Initial Displacement"
      Block: "block_1"
      Coordinate: "x"
      Value: "1.2e-3*x"
  Solver:
    Initial Time: 0.0
    Final Time: 1.0e-9
    Verlet:
      Fixed dt: 1.0e-9
  Output:
    Output Filename: "pals_broken_bonds"
    Output Frequency: 1000
    Output Variables:
      Displacement: true
      Force_Density: true
      Dilatation: true
      Weighted_Volume: true
      Damage: true
      Stored_Elastic_Energy_Density: true
      Stored_Elastic_Energy: true
      Global_Strain_Energy: true
