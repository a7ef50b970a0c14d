# The ductile bar of ../ductile_bar with a fracture-energy damage evolution: the Johnson-Cook
# criterion only initiates damage, then D grows with the plastic displacement over
# u_f = 2 G_f / sigma_0 (G_f = 1.39e4 J/m^2 = (1 - nu^2) K_IC^2 / E for K_IC = 55 MPa m^0.5, an
# assumed handbook value for the steel). The `check` file asserts that the bar still fails
# (damage reaches 1 in the neck); the gold file holds 1 and 2 ranks to the same answer. The
# energy balance of the evolution law itself is a unit test (tests/johnson_cook_damage_test.cpp).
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
      Melting Temperature: 1793.0
      Fracture Energy: 1.39e4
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
    Final Time: 2.0e-4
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
    Furthest initiated:
      Compute Class: "Block_Data"
      Calculation Type: "Maximum"
      Block: "block_2"
      Variable: "Damage_Initiation"
      Output Label: "Max_Damage_Initiation"
  Output:
    Output Filename: "ductile_bar_fracture_energy"
    Output Frequency: 300
    Output Variables:
      Displacement: true
      Ductile_Damage: true
      Damage_Initiation: true
      Damage: true
      Equivalent_Plastic_Strain: true
      Temperature: true
      Max_Ductile_Damage: true
      Max_Temperature: true
      Max_Damage_Initiation: true
