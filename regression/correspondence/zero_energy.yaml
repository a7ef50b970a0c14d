# Zero-energy modes of the correspondence formulation: a free 10^3 steel block (spacing 1 mm,
# horizon 3.015 mm) given a random initial velocity field (0.1 m/s, uncorrelated from point to
# point). The total non-uniform deformation sum_i Nonuniform_Deformation grows without
# stabilization (nothing resists the modes that keep F unchanged) and stays bounded with it.
# run_zero_energy.sh substitutes STABILIZATION and COEFFICIENT.
Peridigm:
  Discretization:
    Type: "PdQuickGrid"
    NeighborhoodType: "Spherical"
    TensorProduct3DMeshGenerator:
      Type: "PdQuickGrid"
      X Origin: 0.0
      Y Origin: 0.0
      Z Origin: 0.0
      X Length: 0.010
      Y Length: 0.010
      Z Length: 0.010
      Number Points X: 10
      Number Points Y: 10
      Number Points Z: 10
  Materials:
    Steel:
      Material Model: "Elastic Correspondence"
      Density: 7800.0
      Bulk Modulus: 160.0e9
      Shear Modulus: 79.3e9
      Stabilization Type: "STABILIZATION"
      Hourglass Coefficient: COEFFICIENT
  Blocks:
    All:
      Block Names: "block_1"
      Material: "Steel"
      Horizon: 0.003015
  Boundary Conditions:
    Noise X:
      Type: "Initial Velocity"
      Block: "block_1"
      Coordinate: "x"
      Value: "0.1*(2*(sin(12345.678*x+45678.91*y+78901.23*z)*43758.5453-floor(sin(12345.678*x+45678.91*y+78901.23*z)*43758.5453))-1)"
    Noise Y:
      Type: "Initial Velocity"
      Block: "block_1"
      Coordinate: "y"
      Value: "0.1*(2*(sin(12345.678*x+45678.91*y+78901.23*z+1.7)*43758.5453-floor(sin(12345.678*x+45678.91*y+78901.23*z+1.7)*43758.5453))-1)"
    Noise Z:
      Type: "Initial Velocity"
      Block: "block_1"
      Coordinate: "z"
      Value: "0.1*(2*(sin(12345.678*x+45678.91*y+78901.23*z+3.1)*43758.5453-floor(sin(12345.678*x+45678.91*y+78901.23*z+3.1)*43758.5453))-1)"
  Solver:
    Initial Time: 0.0
    Final Time: 2.0e-5
    Verlet:
      Fixed dt: 5.0e-8
  Compute Class Parameters:
    Nonuniform:
      Compute Class: "Block_Data"
      Calculation Type: "Sum"
      Block: "block_1"
      Variable: "Nonuniform_Deformation"
      Output Label: "Total_Nonuniform_Deformation"
  Output:
    Output Filename: "zero_energy"
    Output Frequency: 10
    Output Variables:
      Total_Nonuniform_Deformation: true
      Global_Kinetic_Energy: true
