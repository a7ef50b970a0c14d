# Two points joined by one bond, released with velocities +1 and -1 m/s towards each other:
# a harmonic oscillator whose frequency follows from the material alone (regression/README.md).
#   LPS: omega^2 = 36 K / (rho |xi|^2)  ->  omega = 2.4494897428e+07 rad/s
Peridigm:
  Discretization:
    Type: "PdQuickGrid"
    TensorProduct3DMeshGenerator:
      X Origin: -0.001
      Y Origin: -0.0005
      Z Origin: -0.0005
      X Length: 0.002
      Y Length: 0.001
      Z Length: 0.001
      Number Points X: 2
      Number Points Y: 1
      Number Points Z: 1
  Materials:
    Steel:
      Material Model: "Elastic"
      Density: 7800.0
      Bulk Modulus: 130000000000.0
      Shear Modulus: 78.0e9
  Blocks:
    All:
      Block Names: "block_1"
      Material: "Steel"
      Horizon: 0.0015
  Boundary Conditions:
    Left Node Set: "1"
    Right Node Set: "2"
    Push Left:
      Type: "Initial Velocity"
      Node Set: "Left Node Set"
      Coordinate: "x"
      Value: "1.0"
    Push Right:
      Type: "Initial Velocity"
      Node Set: "Right Node Set"
      Coordinate: "x"
      Value: "-1.0"
  Solver:
    Initial Time: 0.0
    Final Time: 5.1301993206e-07
    Verlet:
      Fixed dt: 6.4127491508e-10
  Output:
    Output Filename: "two_point_lps"
    Output Frequency: 20
    Output Variables:
      Displacement: true
      Velocity: true
      Force: true
      Stored_Elastic_Energy: true
      Global_Kinetic_Energy: true
      Global_Strain_Energy: true
