# Parallel consistency of contact with a history per pair (Short Range Force `Friction Model:
# "Stick Slip"`, each pair's elastic slip): cubes_damped.yaml's two cubes of different materials
# thrown at each other obliquely, with the pairs' friction a tangential spring. A pair whose points
# lie on two ranks keeps its slip on both, and the two must stay opposite for the forces to
# balance; the slips must also survive the rebuilds of the contact list as the cubes slide.
Peridigm:
  Discretization:
    Type: "Text File"
    Input Mesh File: "../contact/two_cubes.txt"
    Omit Bonds Between Blocks: "All"
  Materials:
    Steel:
      Material Model: "Elastic"
      Density: 7800.0
      Bulk Modulus: 160.0e9
      Shear Modulus: 79.3e9
    Aluminium:
      Material Model: "Elastic"
      Density: 2700.0
      Bulk Modulus: 70.0e9
      Shear Modulus: 26.0e9
  Blocks:
    Left:
      Block Names: "block_1"
      Material: "Steel"
      Horizon: 0.003015
    Right:
      Block Names: "block_2"
      Material: "Aluminium"
      Horizon: 0.003015
  Contact:
    Search Radius: 0.0012
    Models:
      Damped:
        Contact Model: "Short Range Force"
        Contact Radius: 0.0009
        Spring Constant: 1.6e12
        Friction Coefficient: 0.3
        Damping Ratio: 0.5
        Friction Model: "Stick Slip"
    Interactions:
      Cube on cube:
        First Block: "block_1"
        Second Block: "block_2"
        Contact Model: "Damped"
  Boundary Conditions:
    Left X:
      Type: "Initial Velocity"
      Block: "block_1"
      Coordinate: "x"
      Value: "50.0"
    Left Y:
      Type: "Initial Velocity"
      Block: "block_1"
      Coordinate: "y"
      Value: "20.0"
    Right X:
      Type: "Initial Velocity"
      Block: "block_2"
      Coordinate: "x"
      Value: "-50.0"
  Solver:
    Initial Time: 0.0
    Final Time: 4.0e-5
    Verlet:
      Safety Factor: 0.8
  Output:
    Output Filename: "cubes_stick"
    Output Frequency: 50
    Output Variables:
      Displacement: true
      Velocity: true
      Force: true
      Dilatation: true
      Stored_Elastic_Energy: true
      Global_Kinetic_Energy: true
      Global_Strain_Energy: true
