# The default scene (an expanding steel ring that fragments) in two solver lists, with
# checkpoints every 40 steps: the deck of the restart tests (regression/restart/run_restart.sh).
Peridigm:
  Discretization:
    Type: "PdQuickGrid"
    TensorProductCylinderMeshGenerator:
      Inner Radius: 0.020
      Outer Radius: 0.025
      Cylinder Length: 0.005
      Number Points Radius: 4
  Materials:
    Steel:
      Material Model: "Elastic"
      Density: 7800.0
      Bulk Modulus: 160.0e9
      Shear Modulus: 79.3e9
  Damage Models:
    Brittle:
      Damage Model: "Critical Stretch"
      Critical Stretch: 0.02
  Blocks:
    Ring:
      Block Names: "block_1"
      Material: "Steel"
      Damage Model: "Brittle"
      Horizon: 0.0037
  Boundary Conditions:
    Radial Velocity X:
      Type: "Initial Velocity"
      Block: "block_1"
      Coordinate: "x"
      Value: "150.0*(1.0 + 0.3*sin(6.0*atan2(y, x)))*x/sqrt(x*x + y*y)"
    Radial Velocity Y:
      Type: "Initial Velocity"
      Block: "block_1"
      Coordinate: "y"
      Value: "150.0*(1.0 + 0.3*sin(6.0*atan2(y, x)))*y/sqrt(x*x + y*y)"
  Restart:
    Directory: "checkpoints"
    Interval Steps: 40
    Keep: 3
  Solver 1:
    Initial Time: 0.0
    Final Time: 3.0e-5
    Verlet:
      Safety Factor: 0.8
  Solver 2:
    Initial Time: 3.0e-5
    Final Time: 6.0e-5
    Verlet:
      Safety Factor: 0.6
  Output:
    Output Filename: "ring"
    Output Frequency: 25
    Output Variables:
      Displacement: true
      Velocity: true
      Damage: true
      Dilatation: true
      Number_Of_Neighbors: true
      Global_Kinetic_Energy: true
      Global_Strain_Energy: true
