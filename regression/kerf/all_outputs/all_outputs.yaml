# Every output variable Kerf has, on a small LPS block with critical-stretch damage hit by a
# velocity pulse; Volume, Horizon and Radius are checked against their definitions.
Peridigm:
  Discretization:
    Type: "PdQuickGrid"
    NeighborhoodType: "Spherical"
    TensorProduct3DMeshGenerator:
      X Origin: 0.0
      Y Origin: 0.0
      Z Origin: 0.0
      X Length: 0.008
      Y Length: 0.006
      Z Length: 0.006
      Number Points X: 8
      Number Points Y: 6
      Number Points Z: 6
  Materials:
    Steel:
      Material Model: "Elastic"
      Density: 7800.0
      Bulk Modulus: 160.0e9
      Shear Modulus: 79.3e9
  Damage Models:
    Brittle:
      Damage Model: "Critical Stretch"
      Critical Stretch: 0.001
  Blocks:
    All:
      Block Names: "block_1"
      Material: "Steel"
      Damage Model: "Brittle"
      Horizon: 0.003015
  Boundary Conditions:
    Pulse:
      Type: "Initial Velocity"
      Block: "block_1"
      Coordinate: "x"
      Value: "if(x < 0.002){value = -40.0;} else{value = 0.0;}"
    Gravity:
      Type: "Body Force"
      Block: "block_1"
      Coordinate: "z"
      Value: "-7800.0*9.81"
  Solver:
    Initial Time: 0.0
    Final Time: 2.0e-6
    Verlet:
      Safety Factor: 0.8
  Output:
    Output Filename: "all_outputs"
    Output Frequency: 5
    Output Variables:
      Displacement: true
      Velocity: true
      Acceleration: true
      Force: true
      Force_Density: true
      Volume: true
      Horizon: true
      Radius: true
      Dilatation: true
      Weighted_Volume: true
      Stored_Elastic_Energy: true
      Element_Id: true
      Proc_Num: true
      Number_Of_Neighbors: true
      Damage: true
      Global_Kinetic_Energy: true
      Global_Strain_Energy: true
