# A Disk bond filter across the middle of a bar cuts every bond between its halves: the left
# half is set moving, and the right half must not move at all (kerf-check nodal-max = 0).
Peridigm:
  Discretization:
    Type: "PdQuickGrid"
    NeighborhoodType: "Spherical"
    TensorProduct3DMeshGenerator:
      X Origin: 0.0
      Y Origin: 0.0
      Z Origin: 0.0
      X Length: 0.02
      Y Length: 0.004
      Z Length: 0.004
      Number Points X: 20
      Number Points Y: 4
      Number Points Z: 4
    Bond Filters:
      Cut:
        Type: "Disk"
        Center_X: 0.01
        Center_Y: 0.002
        Center_Z: 0.002
        Normal_X: 1.0
        Normal_Y: 0.0
        Normal_Z: 0.0
        Radius: 0.01
  Materials:
    Steel:
      Material Model: "Elastic"
      Density: 7800.0
      Bulk Modulus: 160.0e9
      Shear Modulus: 79.3e9
  Blocks:
    All:
      Block Names: "block_1"
      Material: "Steel"
      Horizon: 0.003015
  Boundary Conditions:
    Kick Left Half:
      Type: "Initial Velocity"
      Block: "block_1"
      Coordinate: "x"
      Value: "if(x < 0.01){value = -5.0;} else{value = 0.0;}"
  Solver:
    Initial Time: 0.0
    Final Time: 5.0e-6
    Verlet:
      Safety Factor: 0.8
  Output:
    Output Filename: "disk_filter_split"
    Output Frequency: 10
    Output Variables:
      Displacement: true
      Velocity: true
      Number_Of_Neighbors: true
      Global_Kinetic_Energy: true
