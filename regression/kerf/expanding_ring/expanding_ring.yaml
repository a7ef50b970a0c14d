# Kerf's default scene (input_decks/expanding_ring) with fewer outputs, for the regression suite: a steel ring driven outward by a radial initial velocity stretches until
# its bonds break and it fragments (the classic expanding-ring test of dynamic fracture).
# A 30% six-lobed modulation of the speed seeds where necks form: the ring breaks into about a
# dozen fragments (damage bands every 30 degrees at the end of the run).
# Run: build/kerf input_decks/expanding_ring/expanding_ring.yaml ; open expanding_ring.e in ParaView
# and colour by Damage (warp by Displacement to see the fragments fly apart).
Peridigm:
  Discretization:
    Type: "PdQuickGrid"
    TensorProductCylinderMeshGenerator:
      Inner Radius: 0.020
      Outer Radius: 0.025
      Cylinder Length: 0.005
      Number Points Radius: 6
  Materials:
    Steel:
      Material Model: "Elastic"
      Density: 7800.0
      Bulk Modulus: 160.0e9
      Shear Modulus: 79.3e9
  Damage Models:
    Brittle:
      Damage Model: "Critical Stretch"
      Critical Stretch: 0.02
  Blocks:
    Ring:
      Block Names: "block_1"
      Material: "Steel"
      Damage Model: "Brittle"
      Horizon: 0.0025
  Boundary Conditions:
    Radial Velocity X:
      Type: "Initial Velocity"
      Block: "block_1"
      Coordinate: "x"
      Value: "150.0*(1.0 + 0.3*sin(6.0*atan2(y, x)))*x/sqrt(x*x + y*y)"
    Radial Velocity Y:
      Type: "Initial Velocity"
      Block: "block_1"
      Coordinate: "y"
      Value: "150.0*(1.0 + 0.3*sin(6.0*atan2(y, x)))*y/sqrt(x*x + y*y)"
  Solver:
    Initial Time: 0.0
    Final Time: 6.0e-5
    Verlet:
      Safety Factor: 0.8
  Output:
    Output Filename: "expanding_ring"
    Output Frequency: 139
    Output Variables:
      Displacement: true
      Damage: true
      Global_Kinetic_Energy: true
      Global_Strain_Energy: true
