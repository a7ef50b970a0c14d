# Kerf's own gold (checked against the analytic expectation in `check` before it was accepted).
COORDINATES absolute 1.0E-15
TIME STEPS relative 1.0E-12
GLOBAL VARIABLES relative 1.0E-10 floor 1.0E-30
ELEMENT VARIABLES relative 1.0E-10 floor 1.0E-20
# Interior force densities are zero up to round-off of bond forces of order K eps / h ~ 1e10.
NODAL VARIABLES relative 1.0E-10 floor 1.0E-20
	DisplacementX relative 1.0E-10 floor 1.0E-20
	DisplacementY relative 1.0E-10 floor 1.0E-20
	DisplacementZ relative 1.0E-10 floor 1.0E-20
	Force_DensityX relative 1.0E-10 floor 1.0E-2
	Force_DensityY relative 1.0E-10 floor 1.0E-2
	Force_DensityZ relative 1.0E-10 floor 1.0E-2
