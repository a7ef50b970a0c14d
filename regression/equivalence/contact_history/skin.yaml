# Contact history equivalence (with every_step.yaml): contact_search/skin.yaml with the
# fragments' friction `Stick Slip`, which keeps an elastic slip per contact pair. This deck
# rebuilds the contact list only when needed; every_step.yaml at every step (`Search Frequency:
# 1`). Each rebuild must carry every listed pair's slip over to the new list, so the outputs
# agree exactly; a pair whose slip were dropped or given to another pair at a rebuild would
# change the forces.
Peridigm:
  Discretization:
    Type: "PdQuickGrid"
    NeighborhoodType: "Spherical"
    TensorProduct3DMeshGenerator:
      X Origin: -0.006
      Y Origin: -0.003
      Z Origin: -0.006
      X Length: 0.012
      Y Length: 0.006
      Z Length: 0.006
      Number Points X: 12
      Number Points Y: 6
      Number Points Z: 6
  Materials:
    Granite:
      Material Model: "Elastic"
      Density: 2630.0
      Young's Modulus: 50.0e9
      Poisson's Ratio: 0.22
  Damage Models:
    Rock Failure:
      Damage Model: "Tension Compression Stretch"
      Critical Stretch: 0.0022
      Critical Compressive Stretch: 0.2
  Blocks:
    Rock:
      Block Names: "block_1"
      Material: "Granite"
      Damage Model: "Rock Failure"
      Horizon: 0.0032
  Contact:
    Search Radius: 0.0015
    Broken Bonds: "Touch"
    Models:
      Fragments:
        Contact Model: "Short Range Force"
        Contact Radius: 0.0009
        Spring Constant: 29.8e9
        Friction Coefficient: 0.5
        Friction Model: "Stick Slip"
    Interactions:
      Self Contact:
        Contact Model: "Fragments"
  Rigid Bodies:
    Ball:
      Shape: "Sphere"
      Diameter: 0.008
      Position Z: "0.0045 - 100.0*t"
      Friction Coefficient: 0.2
      Penalty Stiffness: 2.98e17
    Floor:
      Shape: "Half Space"
      Position Z: "-0.006"
      Normal Z: 1.0
      Friction Coefficient: 0.5
      Penalty Stiffness: 2.98e17
  Solver:
    Initial Time: 0.0
    Final Time: 4.0e-5
    Verlet:
      Safety Factor: 0.7
  Output:
    Output File Type: "ExodusII"
    Output Filename: "skin"
    Output Frequency: 100
    Output Variables:
      Displacement: true
      Velocity: true
      Force: true
      Damage: true
      Contact_Force_Density: true
