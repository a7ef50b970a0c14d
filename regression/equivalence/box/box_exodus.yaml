# The same 12 x 6 x 6 mm box as an Exodus hex mesh (made by regression/kerf/checks/make_hex_mesh.cpp); box_grid, box_text and box_exodus must give the same answer.
Peridigm:
  Discretization:
    Type: "Exodus"
    Input Mesh File: "box.g"
  Materials:
    Aluminium:
      Material Model: "Elastic"
      Density: 2700.0
      Bulk Modulus: 70.0e9
      Shear Modulus: 26.0e9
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
      Value: "2.0*(x - 0.006)/0.006"
    Twist:
      Type: "Initial Velocity"
      Block: "block_1"
      Coordinate: "y"
      Value: "1.0*(z - 0.003)/0.003"
  Solver:
    Initial Time: 0.0
    Final Time: 4.0e-6
    Verlet:
      Fixed dt: 1.0e-7
  Output:
    Output Filename: "box_exodus"
    Output Frequency: 10
    Output Variables:
      Displacement: true
      Velocity: true
      Force: true
      Dilatation: true
      Weighted_Volume: true
      Number_Of_Neighbors: true
      Stored_Elastic_Energy: true
      Global_Kinetic_Energy: true
