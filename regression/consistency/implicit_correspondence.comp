# Implicit on a yielding correspondence box, serial against 2 and 3 ranks: the ranks' sums round
# differently, and the CG and Newton iterates follow. Measured: 3e-17 m in displacement (scale
# 2e-5 m), 6e-11 m/s in velocity (10 m/s), 6e-15 in plastic strain (5e-3), 7e-4 Pa in stress
# (1e8 Pa); the tolerances are about 300 times those, 1e-9 of each scale.
COORDINATES absolute 0.0
TIME STEPS relative 1.0E-12
GLOBAL VARIABLES relative 1.0E-9 floor 1.0E-12
NODAL VARIABLES absolute 1.0E-14
	DisplacementX absolute 1.0E-14
	DisplacementY absolute 1.0E-14
	DisplacementZ absolute 1.0E-14
	VelocityX absolute 1.0E-8
	VelocityY absolute 1.0E-8
	VelocityZ absolute 1.0E-8
ELEMENT VARIABLES absolute 1.0E-12
	Equivalent_Plastic_Strain absolute 2.0E-12
	Von_Mises_Stress absolute 0.2
