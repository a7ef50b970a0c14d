# Kerf's own gold (checked against the analytic expectation in `check` before it was accepted).
COORDINATES absolute 1.0E-15
TIME STEPS relative 1.0E-12
GLOBAL VARIABLES relative 1.0E-10 floor 1.0E-30
ELEMENT VARIABLES relative 1.0E-10 floor 1.0E-20
# Force densities are sums of bond forces of order K eps / dx ~ 3e11 N/m^3 that cancel to
# 1e4..1e10 near the broken bonds: another rank count sums in another order and moves them by
# ~1e-3 N/m^3 (1.5e-8 of a cancelled 4e4): relative 1e-7 above a floor of 1e3 (3e-9 of the scale).
NODAL VARIABLES relative 1.0E-10 floor 1.0E-20
	DisplacementX relative 1.0E-10 floor 1.0E-20
	DisplacementY relative 1.0E-10 floor 1.0E-20
	DisplacementZ relative 1.0E-10 floor 1.0E-20
	Force_DensityX relative 1.0E-7 floor 1.0E3
	Force_DensityY relative 1.0E-7 floor 1.0E3
	Force_DensityZ relative 1.0E-7 floor 1.0E3
