# pals_broken_bonds with `Damaged Multipliers: "Keep"` (Peridigm's Pals): the cube in uniaxial
# strain 1.2e-3 x with Critical Stretch 1e-3, where 4-13% of each point's bonds break at the first
# force evaluation. The points keep their intact Lagrange multipliers (checked against the same
# cube without damage: an interior point, id 800, and the corner, id 1, to 1e-12) and the broken
# bonds lose their share: the global strain energy is 0.2003 J against 0.2911 J when the
# multipliers are recomputed (pals_broken_bonds), and the dilatation of an interior point is
# 1.056e-3 instead of 1.2e-3.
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
      Damaged Multipliers: "Keep"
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
    Output Filename: "pals_broken_bonds_keep"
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
      Lagrange_Multiplier_Dilatation_1: true
      Lagrange_Multiplier_Deviatoric_1: true
