# The cube of pals_uniaxial_cube stretched progressively: every point is prescribed
# u = 2.1e-3 x t / T over 10 Verlet steps (T = 1e-8 s), with Critical Stretch 1e-3. Bonds break
# from step 5 on, the nearest to x first (stretch eps(t) cos^2 of the bond's angle to x), a new
# set at each step up to about 46 degrees at the end; each time the damaged points' Lagrange
# multipliers are recomputed from their surviving bonds. At T/2 (4-13% of the bonds broken) every
# point stores the local energy density of the affine state, and the total strain energy is
# (K + 4G/3) eps^2 / 2 V = 0.22289904 J at eps = 1.05e-3 (check: 1%; measured:
# regression/README.md). Later the broken cones widen past what the surviving bonds can carry
# with a positive deviatoric influence function, and the points keep their intact multipliers
# (materials/pals/pals_kernels.hpp): the gold records that. The steps' thresholds are away from
# every lattice bond's cos^2, so the same bonds break on any rank count.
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
      Type: "Prescribed Displacement"
      Block: "block_1"
      Coordinate: "x"
      Value: "2.1e-3*x*t/1.0e-8"
  Solver:
    Initial Time: 0.0
    Final Time: 1.0e-8
    Verlet:
      Fixed dt: 1.0e-9
  Output:
    Output Filename: "pals_progressive_damage"
    Output Frequency: 5
    Output Variables:
      Displacement: true
      Force_Density: true
      Dilatation: true
      Weighted_Volume: true
      Damage: true
      Stored_Elastic_Energy_Density: true
      Stored_Elastic_Energy: true
      Global_Strain_Energy: true
