# Two points joined by one bond, released with velocities +1 and -1 m/s towards each other:
# a harmonic oscillator whose frequency follows from the material alone (regression/README.md).
#   PMB: omega^2 = 2 c V / (rho |xi|), c = 18 K / (pi delta^4)  ->  omega = 6.1421182128e+06 rad/s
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
      Material Model: "Elastic Bond Based"
      Density: 7800.0
      Bulk Modulus: 130000000000.0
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
    Final Time: 2.0459343469e-06
    Verlet:
      Fixed dt: 2.5574179336e-09
  Output:
    Output Filename: "two_point_pmb"
    Output Frequency: 20
    Output Variables:
      Displacement: true
      Velocity: true
      Force: true
      Stored_Elastic_Energy: true
      Global_Kinetic_Energy: true
      Global_Strain_Energy: true
