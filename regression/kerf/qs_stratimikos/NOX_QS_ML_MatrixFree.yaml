# Kerf's case: Peridigm's NOX_QS_Newton_AztecOOPrec deck with Kerf's matrix-free Jacobian and
# Peridigm's "ML" preconditioner, which Kerf runs as MueLu on the bonds' spring stiffness (CG on the
# exact tangent); compared with that deck's gold. On 384 points multigrid does not save CG
# iterations (105 against Jacobi's 79); PrecrackedPlate_MatrixFreeMueLu is the case a fallback
# to Jacobi cannot pass.
Peridigm:

#     Units are CGS
#       mass          g
#       length        cm
#       time          s
#       density       g/cm^3
#       force         dyne
#       pressure      dyne/cm^2
#       velocity      cm/s
#       acceleration  cm/s^2
#       energy        erg

  Verbose: false
  Discretization:
      Type: "Exodus"
      Input Mesh File: "../../peridigm/NOX_QS/NOX_QS.g"

  Materials:
      My Material:
        Material Model: "Elastic"
        Density: 8.05
        Bulk Modulus: 160.0e10
        Shear Modulus: 79.3e10

  Blocks:
      My Block:
        Block Names: "block_1 block_2 block_3"
        Material: "My Material"
        Horizon: 0.751

  Boundary Conditions:
      Prescribed Displacement Left X:
        Type: "Prescribed Displacement"
        Node Set: "nodelist_1"
        Coordinate: "x"
        Value: "0.01*x"
      Prescribed Displacement Left Y:
        Type: "Prescribed Displacement"
        Node Set: "nodelist_2"
        Coordinate: "y"
        Value: "0.0"
      Prescribed Displacement Left Z:
        Type: "Prescribed Displacement"
        Node Set: "nodelist_3"
        Coordinate: "z"
        Value: "0.0"
      Prescribed Displacement Right X:
        Type: "Prescribed Displacement"
        Node Set: "nodelist_4"
        Coordinate: "x"
        Value: "0.01*x"
      Prescribed Displacement Right Y:
        Type: "Prescribed Displacement"
        Node Set: "nodelist_5"
        Coordinate: "y"
        Value: "0.0"
      Prescribed Displacement Right Z:
        Type: "Prescribed Displacement"
        Node Set: "nodelist_6"
        Coordinate: "z"
        Value: "0.0"

  Solver:
      Initial Time: 0.0
      Final Time: 1.0
      NOXQuasiStatic:
        Nonlinear Solver: "Line Search Based"
        Number of Load Steps: 1
        Max Solver Iterations: 100
        Relative Tolerance: 1.0e-9
        Max Age Of Prec: 50
        Direction:
          Method: "Newton"
          Newton:
            Linear Solver:
              Jacobian Operator: "Matrix-Free"
              Preconditioner: "ML"
        Line Search:
          Method: "Polynomial"

  Output:
      Output File Type: "ExodusII"
      Output Filename: "NOX_QS_ML_MatrixFree"
      Output Frequency: 1
      Output Variables:
        Displacement: true
        Velocity: true
        Force: true
        Volume: true
        Radius: true
        Nonlinear_Solver_Iterations: true
