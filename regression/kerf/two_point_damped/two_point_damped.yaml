# two_point_pmb (two points joined by one PMB bond, released at +1 and -1 m/s towards each other)
# with Verlet's Numerical Damping eta = 0.0025: the velocity loses 0.25 % per step, a viscous damping
# c = -ln(1 - eta)/dt = 9.7877e5 1/s, so the oscillation (omega = 6.1421182128e+06 rad/s) decays
# as e^(-c t/2): to e^-2 = 0.135 of its amplitude over these four periods (1,600 steps).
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
    Final Time: 4.0918686938e-06
    Verlet:
      Fixed dt: 2.5574179336e-09
      Numerical Damping: 0.0025
  Output:
    Output Filename: "two_point_damped"
    Output Frequency: 20
    Output Variables:
      Displacement: true
      Velocity: true
      Force: true
      Stored_Elastic_Energy: true
      Global_Kinetic_Energy: true
      Global_Strain_Energy: true
