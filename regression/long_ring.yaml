# The default scene run a hundred times longer: long enough to be interrupted (run_interrupt.sh).
Peridigm:
  Discretization:
    Type: "PdQuickGrid"
    TensorProductCylinderMeshGenerator:
      Inner Radius: 0.020
      Outer Radius: 0.025
      Cylinder Length: 0.005
      Number Points Radius: 6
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
      Horizon: 0.0025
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
  Solver:
    Initial Time: 0.0
    Final Time: 6.0e-3
    Verlet:
      Safety Factor: 0.8
  Output:
    Output Filename: "expanding_ring"
    Output Frequency: 50
    Output Variables:
      Displacement: true
      Velocity: true
      Damage: true
      Dilatation: true
      Number_Of_Neighbors: true
      Element_Id: true
      Proc_Num: true
      Global_Kinetic_Energy: true
      Global_Strain_Energy: true
