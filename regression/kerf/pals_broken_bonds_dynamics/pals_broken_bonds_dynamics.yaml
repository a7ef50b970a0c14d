# Stability of PALS under bond damage: the cube of pals_broken_bonds at u = 2e-3 x, where every
# bond within about 45 degrees of x breaks at the first force evaluation (24-44% of each point's
# bonds), left to vibrate for 163 Verlet steps (2e-5 s, safety factor 0.7). Multipliers recomputed
# from such belt-shaped neighborhoods give the affine energy density exactly but make sigma
# negative on some bonds: the strain energy went negative within 10 steps and the kinetic energy
# reached 4e4 times the initial strain energy. With the admissibility rule of
# materials/pals/pals_kernels.hpp those points keep their intact multipliers, and the total energy
# only falls (by 57%, as further bonds break): check `energy` at 60%, and no point moves further
# than 1e-4 m (the initial displacement is at most 2.4e-5 m).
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
      Value: "2.0e-3*x"
  Solver:
    Initial Time: 0.0
    Final Time: 2.0e-5
    Verlet:
      Safety Factor: 0.7
  Output:
    Output Filename: "pals_broken_bonds_dynamics"
    Output Frequency: 10
    Output Variables:
      Displacement: true
      Force_Density: true
      Dilatation: true
      Weighted_Volume: true
      Damage: true
      Stored_Elastic_Energy_Density: true
      Stored_Elastic_Energy: true
      Global_Strain_Energy: true
      Global_Kinetic_Energy: true
