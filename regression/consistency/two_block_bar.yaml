# Parallel consistency: an elastic two-block bar (LPS block glued to a PMB block) pulled at one
# end by a prescribed displacement ramp, with a body force and two solver lists run in order.
# Serial and parallel runs must agree to round-off (see consistency.comp).
Peridigm:
  Discretization:
    Type: "Text File"
    Input Mesh File: "two_block_bar.txt"
    Influence Function: "Parabolic Decay"
  Materials:
    Soft:
      Material Model: "Elastic"
      Density: 2700.0
      Young's Modulus: 70.0e9
      Poisson's Ratio: 0.3
    Stiff:
      Material Model: "Elastic Bond Based"
      Density: 7800.0
      Bulk Modulus: 160.0e9
  Blocks:
    Left:
      Block Names: "block_1"
      Material: "Soft"
      Horizon: 0.003015
    Right:
      Block Names: "block_3"
      Material: "Stiff"
      Horizon: "0.003015"
  Boundary Conditions:
    Pulled End Node Set: "pulled_end.txt"
    Pull:
      Type: "Prescribed Displacement"
      Node Set: "Pulled End Node Set"
      Coordinate: "x"
      Value: "-2.0e-6*t/1.0e-6"
    Sag:
      Type: "Body Force"
      Block: "block_3"
      Coordinate: "z"
      Value: "-1.0e9*x"
  Solver 1:
    Initial Time: 0.0
    Final Time: 2.0e-6
    Verlet:
      Safety Factor: 0.7
  Solver 2:
    Initial Time: 2.0e-6
    Final Time: 4.0e-6
    Verlet:
      Fixed dt: 5.0e-8
  Output:
    Output Filename: "two_block_bar"
    Output Frequency: 10
    Output Variables:
      Displacement: true
      Velocity: true
      Force: true
      Dilatation: true
      Stored_Elastic_Energy: true
      Global_Kinetic_Energy: true
      Global_Strain_Energy: true
