# Fail At Melting: the ductile bar of ../ductile_bar with the damage model's Melting Temperature
# set to 330 K (the material keeps 1793 K, so it goes on hardening and heating as before). The
# neck passes 330 K within the first 300 steps (352 K there in ../ductile_bar_fracture_energy),
# long before its Johnson-Cook damage sum could reach 1 (0 to 0.15 at that record in the other
# two bar cases), so the `check` asserts that points have failed by the first record after the
# start: only the melting rule can have failed them.
Peridigm:
  Discretization:
    Type: "Text File"
    Input Mesh File: "../ductile_bar/bar.txt"
  Materials:
    AISI 4340:
      Material Model: "Johnson Cook Correspondence"
      Density: 7830.0
      Young's Modulus: 200.0e9
      Poisson's Ratio: 0.29
      Yield Stress: 792.0e6
      Hardening Constant: 510.0e6
      Hardening Exponent: 0.26
      Strain Rate Constant: 0.014
      Thermal Softening Exponent: 1.03
      Reference Temperature: 293.0
      Melting Temperature: 1793.0
      Specific Heat: 477.0
      Taylor Quinney Coefficient: 0.9
  Damage Models:
    JC:
      Damage Model: "Johnson Cook"
      D1: 0.05
      D2: 3.44
      D3: -2.12
      D4: 0.002
      D5: 0.61
      Reference Temperature: 293.0
      Melting Temperature: 330.0
  Blocks:
    Bar:
      Block Names: "block_1 block_2 block_3"
      Material: "AISI 4340"
      Damage Model: "JC"
      Horizon: 0.003015
  Boundary Conditions:
    Bottom grip:
      Type: "Prescribed Displacement"
      Block: "block_1"
      Coordinate: "z"
      Value: "-50.0*t"
    Top grip:
      Type: "Prescribed Displacement"
      Block: "block_3"
      Coordinate: "z"
      Value: "50.0*t"
  Solver:
    Initial Time: 0.0
    Final Time: 4.0e-5
    Verlet:
      Safety Factor: 0.7
  Compute Class Parameters:
    Most damaged:
      Compute Class: "Block_Data"
      Calculation Type: "Maximum"
      Block: "block_2"
      Variable: "Ductile_Damage"
      Output Label: "Max_Ductile_Damage"
    Hottest:
      Compute Class: "Block_Data"
      Calculation Type: "Maximum"
      Block: "block_2"
      Variable: "Temperature"
      Output Label: "Max_Temperature"
  Output:
    Output Filename: "ductile_bar_melting"
    Output Frequency: 300
    Output Variables:
      Displacement: true
      Ductile_Damage: true
      Damage: true
      Equivalent_Plastic_Strain: true
      Temperature: true
      Max_Ductile_Damage: true
      Max_Temperature: true
