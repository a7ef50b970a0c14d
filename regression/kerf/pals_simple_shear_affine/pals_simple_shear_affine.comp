# pals_simple_shear_affine (Kerf, Verlet, the t = 1 state imposed) against the record at t = 1 of
# Peridigm's regression/Pals_Simple_Shear gold file (pals_simple_shear_affine_gold.e, made with
# ../pals_multipliers/one_record.py 3). Peridigm's .comp tolerances, with floors where its
# "floor 0.0" would compare round-off: forces below 1e-2 N (the largest is 939 N; 1e-5 of it; interior points
# carry 1e-7..1e-6 N of round-off, of either sign), the vanishing off-diagonal dilatation multipliers
# (1e-14 against 3e2..9e3), and the dilatation, which is second order in the shear
# (gamma^2/2 ~ 5e-13) and carries the round-off of the bond extensions |y| - |xi| (1e-7 of the
# bond length, 1e-16 of it lost): absolute 1e-14. Velocities are not compared (the quasi-static
# solver's are du/dt; this run starts at rest).
COORDINATES absolute 1.e-9
TIME STEPS absolute 1.e-14

NODAL VARIABLES relative 1.e-6 floor 0.0
	DisplacementX
	DisplacementY
	DisplacementZ
	ForceX         relative 1.0e-5 floor 1.e-2
	ForceY         relative 1.e-3 floor 1.e-2
	ForceZ         relative 1.e-3 floor 1.e-2

ELEMENT VARIABLES relative 1.e-6 floor 0.0
	Radius
	Volume
	Dilatation                        absolute 1.e-14
	Stored_Elastic_Energy_Density
	Dilatation_Normalization
	Deviatoric_Normalization
	Lagrange_Multiplier_Dilatation_1
	Lagrange_Multiplier_Dilatation_2
	Lagrange_Multiplier_Dilatation_3
	Lagrange_Multiplier_Dilatation_4  relative 1.e-6 floor 1.e-9
	Lagrange_Multiplier_Dilatation_5  relative 1.e-6 floor 1.e-9
	Lagrange_Multiplier_Dilatation_6  relative 1.e-6 floor 1.e-9
	Lagrange_Multiplier_Deviatoric_1
	Lagrange_Multiplier_Deviatoric_2
	Lagrange_Multiplier_Deviatoric_3
	Lagrange_Multiplier_Deviatoric_4
	Lagrange_Multiplier_Deviatoric_5
	Lagrange_Multiplier_Deviatoric_6
