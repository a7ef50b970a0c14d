# Parallel consistency of contact with a dashpot (Short Range Force `Damping Ratio`) and friction:
# two cubes of different materials (regression/contact/two_cubes.txt) thrown at each other
# obliquely. The dashpot weighs each pair by both points' masses, so a rank needs its ghosts'
# densities; with two materials a wrong one would show.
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
    Output Filename: "cubes_damped"
    Output Frequency: 50
    Output Variables:
      Displacement: true
      Velocity: true
      Force: true
      Dilatation: true
      Stored_Elastic_Energy: true
      Global_Kinetic_Energy: true
      Global_Strain_Energy: true
