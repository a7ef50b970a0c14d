# Two steel cubes thrown at each other (run_impact.sh sets the speed: SPEED is half the closing
# speed, in m/s); contact must keep them apart at every step.
Peridigm:
  Discretization:
    Type: "Text File"
    Input Mesh File: "two_cubes.txt"
    Omit Bonds Between Blocks: "All"
  Materials:
    Steel:
      Material Model: "Elastic"
      Density: 7800.0
      Bulk Modulus: 160.0e9
      Shear Modulus: 79.3e9
  Blocks:
    Cubes:
      Block Names: "block_1 block_2"
      Material: "Steel"
      Horizon: 0.003015
  Contact:
    Search Radius: 0.0012
    Models:
      Hard:
        Contact Model: "Short Range Force"
        Contact Radius: 0.0009
        Spring Constant: 1.6e12
    Interactions:
      Cube on cube:
        First Block: "block_1"
        Second Block: "block_2"
        Contact Model: "Hard"
  Boundary Conditions:
    Left:
      Type: "Initial Velocity"
      Block: "block_1"
      Coordinate: "x"
      Value: "SPEED"
    Right:
      Type: "Initial Velocity"
      Block: "block_2"
      Coordinate: "x"
      Value: "-SPEED"
  Solver:
    Initial Time: 0.0
    Final Time: FINAL
    Verlet:
      Safety Factor: 0.8
  Output:
    Output Filename: "impact"
    Output Frequency: 1
    Output Variables:
      Displacement: true
