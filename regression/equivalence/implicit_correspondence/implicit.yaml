# The scene of verlet.yaml with Implicit (Newmark, trapezoidal rule, 10 ns): the correspondence
# material sees each time step as a load step, its rate being the step's displacement increment
# over dt (src/solvers/implicit.cpp). Compared with verlet.yaml (equivalence.comp).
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
    Implicit:
      Fixed dt: 1.0e-8
      Absolute Tolerance: 1.0e-12
  Output:
    Output Filename: "implicit"
    Output Frequency: 40
    Output Variables:
      Displacement: true
      Velocity: true
      Equivalent_Plastic_Strain: true
      Von_Mises_Stress: true
      Global_Kinetic_Energy: true
