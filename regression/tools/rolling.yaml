# A disc cutter rolling (or, with ROLLING set to false, sliding) over an elastic block at a
# fixed penetration, with friction 0.3 (run_tools.sh compares the two). The bottom layer
# (point ids 1-200 of the 20 x 10 x 6 grid) is held.
Peridigm:
  Discretization:
    Type: "PdQuickGrid"
    NeighborhoodType: "Spherical"
    TensorProduct3DMeshGenerator:
      X Origin: 0.0
      Y Origin: -0.01
      Z Origin: -0.012
      X Length: 0.04
      Y Length: 0.02
      Z Length: 0.012
      Number Points X: 20
      Number Points Y: 10
      Number Points Z: 6
  Materials:
    Rock:
      Material Model: "Elastic"
      Density: 2600.0
      Bulk Modulus: 30.0e9
      Shear Modulus: 20.0e9
  Blocks:
    All:
      Block Names: "block_1"
      Material: "Rock"
      Horizon: 0.00603
  Rigid Bodies:
    Disc:
      Shape: "Disc Cutter"
      Diameter: 0.1
      Tip Width: 0.004
      Edge Angle: 30.0
      Axis X: 0.0
      Axis Y: 1.0
      Axis Z: 0.0
      Position X: "-0.012 + 20.0*t"
      Position Z: "0.05 - 0.0003"
      Rolling: ROLLING
      Friction Coefficient: 0.3
      Penalty Stiffness: 7.5e16
  Boundary Conditions:
    Bottom Node Set: "1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200"
    Hold Bottom X:
      Type: "Prescribed Displacement"
      Node Set: "Bottom Node Set"
      Coordinate: "x"
      Value: "0.0"
    Hold Bottom Y:
      Type: "Prescribed Displacement"
      Node Set: "Bottom Node Set"
      Coordinate: "y"
      Value: "0.0"
    Hold Bottom Z:
      Type: "Prescribed Displacement"
      Node Set: "Bottom Node Set"
      Coordinate: "z"
      Value: "0.0"
  Solver:
    Initial Time: 0.0
    Final Time: 1.5e-3
    Verlet:
      Safety Factor: 0.8
  Output:
    Output Filename: "rolling"
    Output Frequency: 20
    Output Variables:
      Displacement: true
