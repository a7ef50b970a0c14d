# Linear cutting machine (LCM) test after Butt & Meschke: a 17-inch TBM disc cutter (0.4318 m)
# rolls over a granite block at a fixed penetration. Placeholders (lcm.py fills them):
# 56 32 16 points, 0.21 0.12 0.06 block size, 0.012, 0.004 penetration, 5.0 rolling speed, -0.04530959576319289 start of
# the disc centre, 0.0 its line of cut across the block (the line is dropped for 0, the default),
# 0.03006191915263858 final time, 2.119e+16 penalty stiffness, DAMAGE the damage model.
# Granite (Colorado red, ../../../shared/REFERENCE.md): rho 2630 kg/m^3, E 50 GPa, nu 0.22
# (K 29.8 GPa, G 20.5 GPa). The block sits in a rigid box (a floor and four walls, friction 0.5).
Peridigm:
  Discretization:
    Type: "PdQuickGrid"
    NeighborhoodType: "Spherical"
    TensorProduct3DMeshGenerator:
      X Origin: 0.0
      Y Origin: -0.06
      Z Origin: -0.06
      X Length: 0.21
      Y Length: 0.12
      Z Length: 0.06
      Number Points X: 56
      Number Points Y: 32
      Number Points Z: 16
  Materials:
    Granite:
      Material Model: "Pals"
      Damaged Multipliers: "Keep"
      Density: 2630.0
      Young's Modulus: 50.0e9
      Poisson's Ratio: 0.22
  Damage Models:
    Rock Failure:
      Damage Model: "Tension Compression Stretch"
      Critical Stretch: 0.00254034
      Critical Compressive Stretch: 0.034641
  Blocks:
    Rock:
      Block Names: "block_1"
      Material: "Granite"
      Damage Model: "Rock Failure"
      Horizon: 0.012
  Contact:
    Search Radius: 0.005625
    Broken Bonds: "Touch"
    Models:
      Fragments:
        Contact Model: "Short Range Force"
        Contact Radius: 0.00375
        Spring Constant: 29.8e9
        Friction Coefficient: 0.2
        Friction Model: "Stick Slip"
    Interactions:
      Self Contact:
        Contact Model: "Fragments"
  Rigid Bodies:
    Disc:
      Shape: "Disc Cutter"
      Diameter: 0.4318
      Tip Width: 0.0127
      Edge Angle: 20.0
      Tip Radius: 0.002
      Axis X: 0.0
      Axis Y: 1.0
      Axis Z: 0.0
      Position X: "-0.04530959576319289 + 5.0*t"
      Position Z: "0.2159 - 0.004"
      Rolling: true
      Friction Coefficient: 0.2
      Penalty Stiffness: 2.119e+16
    Floor:
      Shape: "Half Space"
      Position Z: "-0.06"
      Normal Z: 1.0
      Friction Coefficient: 0.5
      Penalty Stiffness: 2.119e+16
    Back Wall:
      Shape: "Half Space"
      Position X: "0.0"
      Normal X: 1.0
      Normal Z: 0.0
      Friction Coefficient: 0.5
      Penalty Stiffness: 2.119e+16
    Front Wall:
      Shape: "Half Space"
      Position X: "0.21"
      Normal X: -1.0
      Normal Z: 0.0
      Friction Coefficient: 0.5
      Penalty Stiffness: 2.119e+16
    Left Wall:
      Shape: "Half Space"
      Position Y: "-0.06"
      Normal Y: 1.0
      Normal Z: 0.0
      Friction Coefficient: 0.5
      Penalty Stiffness: 2.119e+16
    Right Wall:
      Shape: "Half Space"
      Position Y: "0.06"
      Normal Y: -1.0
      Normal Z: 0.0
      Friction Coefficient: 0.5
      Penalty Stiffness: 2.119e+16
  Solver:
    Initial Time: 0.0
    Final Time: 0.03006191915263858
    Verlet:
      Safety Factor: 0.69
  Output:
    Output Filename: "lcm"
    Output Frequency: 667
    Output Variables:
      Displacement: true
      Damage: true
