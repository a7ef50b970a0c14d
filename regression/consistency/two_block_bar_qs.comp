# The quasi-static two-block bar: as consistency.comp, except Force, compared absolutely. At
# equilibrium the internal force on a free point balances its small body force (1e-4 N) up to the
# converged residual (about 1e-10 N here), so a relative test on it would compare residuals;
# 1e-8 N absolute is still 1e-9 of the largest forces (about 10 N at the clamped end).
COORDINATES absolute 0.0
TIME STEPS absolute 1.0E-20
GLOBAL VARIABLES relative 1.0E-10 floor 1.0E-20
NODAL VARIABLES relative 1.0E-7
	DisplacementX  relative 1.0E-7 floor 1.0E-16
	DisplacementY  relative 1.0E-7 floor 1.0E-16
	DisplacementZ  relative 1.0E-7 floor 1.0E-16
	VelocityX      relative 1.0E-7 floor 1.0E-10
	VelocityY      relative 1.0E-7 floor 1.0E-10
	VelocityZ      relative 1.0E-7 floor 1.0E-10
	ForceX         absolute 1.0E-8
	ForceY         absolute 1.0E-8
	ForceZ         absolute 1.0E-8
ELEMENT VARIABLES relative 1.0E-9
	Dilatation            relative 1.0E-9 floor 1.0E-16
	Stored_Elastic_Energy relative 1.0E-9 floor 1.0E-20
