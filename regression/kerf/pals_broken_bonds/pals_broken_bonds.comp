# Kerf's own gold (checked against the analytic expectation in `check` before it was accepted).
COORDINATES absolute 1.0E-15
TIME STEPS relative 1.0E-12
GLOBAL VARIABLES relative 1.0E-10 floor 1.0E-30
ELEMENT VARIABLES relative 1.0E-10 floor 1.0E-20
# Force densities of bond forces of order K eps / dx ~ 1e10..1e11 N/m^3: round-off of the sums
# (rank counts change their order) is far below the floor.
NODAL VARIABLES relative 1.0E-10 floor 1.0E-20
	DisplacementX relative 1.0E-10 floor 1.0E-20
	DisplacementY relative 1.0E-10 floor 1.0E-20
	DisplacementZ relative 1.0E-10 floor 1.0E-20
	Force_DensityX relative 1.0E-9 floor 1.0
	Force_DensityY relative 1.0E-9 floor 1.0
	Force_DensityZ relative 1.0E-9 floor 1.0
