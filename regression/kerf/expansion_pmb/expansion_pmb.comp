# Kerf's own gold (checked against the analytic expectation in `check` before it was accepted).
COORDINATES absolute 1.0E-15
TIME STEPS relative 1.0E-12
GLOBAL VARIABLES relative 1.0E-10 floor 1.0E-30
ELEMENT VARIABLES relative 1.0E-10 floor 1.00
# Interior force densities are zero up to round-off of bond forces of order c eps V |xi| ~ 1e10 (PMB: noise up to ~0.1).
NODAL VARIABLES relative 1.0E-10 floor 1.00
	DisplacementX relative 1.0E-10 floor 1.00
	DisplacementY relative 1.0E-10 floor 1.00
	DisplacementZ relative 1.0E-10 floor 1.00
	Force_DensityX relative 1.0E-10 floor 1.0
	Force_DensityY relative 1.0E-10 floor 1.0
	Force_DensityZ relative 1.0E-10 floor 1.0
