# Linear cutting machine (LCM) test after Butt & Meschke: a 17-inch TBM disc cutter (0.4318 m)
# rolls over a granite block at a fixed penetration. Placeholders (lcm.py fills them):
# NX NY NZ points, LX LY LZ block size, HORIZON, PEN penetration, SPEED rolling speed, X0 start of
# the disc centre, DISCY its line of cut across the block (the line is dropped for 0, the default),
# FINAL final time, KPEN penalty stiffness, DAMAGE the damage model.
# Granite (Colorado red, ../../../shared/REFERENCE.md): rho 2630 kg/m^3, E 50 GPa, nu 0.22
# (K 29.8 GPa, G 20.5 GPa). The block sits in a rigid box (a floor and four walls, friction 0.5).
Peridigm:
  Discretization:
    Type: "PdQuickGrid"
    NeighborhoodType: "Spherical"
    TensorProduct3DMeshGenerator:
      X Origin: 0.0
      Y Origin: -HALFLY
      Z Origin: -LZ
      X Length: LX
      Y Length: LY
      Z Length: LZ
      Number Points X: NX
      Number Points Y: NY
      Number Points Z: NZ
  Materials:
    Granite:
      Material Model: "Elastic"
      Density: 2630.0
      Young's Modulus: 50.0e9
      Poisson's Ratio: 0.22
  Damage Models:
DAMAGE
  Blocks:
    Rock:
      Block Names: "block_1"
      Material: "Granite"
      Damage Model: "Rock Failure"
      Horizon: HORIZON
  Contact:
    Search Radius: SEARCH
    Broken Bonds: "Touch"
    Models:
      Fragments:
        Contact Model: "Short Range Force"
        Contact Radius: CONTACT
        Spring Constant: 29.8e9
        Friction Coefficient: 0.5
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
      Position X: "X0 + SPEED*t"
      Position Y: "DISCY"
      Position Z: "0.2159 - PEN"
      Rolling: true
      Friction Coefficient: 0.2
      Penalty Stiffness: KPEN
    Floor:
      Shape: "Half Space"
      Position Z: "-LZ"
      Normal Z: 1.0
      Friction Coefficient: 0.5
      Penalty Stiffness: KPEN
    Back Wall:
      Shape: "Half Space"
      Position X: "0.0"
      Normal X: 1.0
      Normal Z: 0.0
      Friction Coefficient: 0.5
      Penalty Stiffness: KPEN
    Front Wall:
      Shape: "Half Space"
      Position X: "LX"
      Normal X: -1.0
      Normal Z: 0.0
      Friction Coefficient: 0.5
      Penalty Stiffness: KPEN
    Left Wall:
      Shape: "Half Space"
      Position Y: "-HALFLY"
      Normal Y: 1.0
      Normal Z: 0.0
      Friction Coefficient: 0.5
      Penalty Stiffness: KPEN
    Right Wall:
      Shape: "Half Space"
      Position Y: "HALFLY"
      Normal Y: -1.0
      Normal Z: 0.0
      Friction Coefficient: 0.5
      Penalty Stiffness: KPEN
  Solver:
    Initial Time: 0.0
    Final Time: FINAL
    Verlet:
      Safety Factor: 0.7
  Output:
    Output Filename: "lcm"
    Output Frequency: OUTFREQ
    Output Variables:
      Displacement: true
      Damage: true
