# A 12 x 6 x 6 mm aluminium box (Isotropic Hardening Correspondence, Kerf's default Wu-Ren
# stabilization) set stretching and twisting at up to 20 m/s: it yields within the first 0.8 us
# and rings for 4 us. Verlet at a quarter of the stable step (5 ns) is the reference; implicit.yaml
# runs the same scene with Newmark (Implicit, 10 ns). They must agree within the time-stepping
# error (equivalence.comp).
Peridigm:
  Discretization:
    Type: "PdQuickGrid"
    NeighborhoodType: "Spherical"
    TensorProduct3DMeshGenerator:
      X Origin: 0.0
      Y Origin: 0.0
      Z Origin: 0.0
      X Length: 0.012
      Y Length: 0.006
      Z Length: 0.006
      Number Points X: 12
      Number Points Y: 6
      Number Points Z: 6
  Materials:
    Aluminium:
      Material Model: "Isotropic Hardening Correspondence"
      Density: 2700.0
      Bulk Modulus: 70.0e9
      Shear Modulus: 26.0e9
      Yield Stress: 100.0e6
      Hardening Modulus: 500.0e6
  Blocks:
    All:
      Block Names: "block_1"
      Material: "Aluminium"
      Horizon: 0.003015
  Boundary Conditions:
    Stretch:
      Type: "Initial Velocity"
      Block: "block_1"
      Coordinate: "x"
      Value: "20.0*(x - 0.006)/0.006"
    Twist:
      Type: "Initial Velocity"
      Block: "block_1"
      Coordinate: "y"
      Value: "10.0*(z - 0.003)/0.003"
  Solver:
    Initial Time: 0.0
    Final Time: 4.0e-6
    Verlet:
      Fixed dt: 5.0e-9
  Output:
    Output Filename: "verlet"
    Output Frequency: 80
    Output Variables:
      Displacement: true
      Velocity: true
      Equivalent_Plastic_Strain: true
      Von_Mises_Stress: true
      Global_Kinetic_Energy: true
