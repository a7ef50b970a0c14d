# Two unbonded points under a body force resting on a rigid half space: the floor's mean normal
# reaction over the run must equal their weight rho g V (run_tools.sh).
Peridigm:
  Discretization:
    Type: "Text File"
    Input Mesh File: "two_points.txt"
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
      Horizon: 0.001
  Rigid Bodies:
    Floor:
      Shape: "Half Space"
      Normal Z: 1.0
      Penalty Stiffness: 1.0e13
  Boundary Conditions:
    Gravity:
      Type: "Body Force"
      Block: "block_1"
      Coordinate: "z"
      Value: "-7800.0*9810.0"
  Solver:
    Initial Time: 0.0
    Final Time: 1.0e-2
    Verlet:
      Safety Factor: 0.1
  Output:
    Output Filename: "resting"
    Output Frequency: 1
    Output Variables:
      Displacement: true
