# The initial record of Pals_multipliers (Kerf) against the first record of Peridigm's
# regression/Pals_Simple_Shear gold file (Pals_multipliers_gold.e, made with one_record.py):
# the PALS Lagrange multipliers and normalizations, which depend on the reference configuration
# only, so no QuasiStatic solver is needed to compare them. Tolerances of Peridigm's .comp for
# element variables (relative 1e-6); the off-diagonal dilatation multipliers that vanish by
# symmetry (Peridigm's are 1e-16..1e-14, round-off of the 6x6 solve) are equal below a floor of
# 1e-9 (the multipliers are 3e2..9e3).
COORDINATES absolute 1.e-9
TIME STEPS absolute 1.e-14

ELEMENT VARIABLES relative 1.e-6 floor 1.e-9
	Volume
	Radius
	Dilatation_Normalization
	Deviatoric_Normalization
	Lagrange_Multiplier_Dilatation_1
	Lagrange_Multiplier_Dilatation_2
	Lagrange_Multiplier_Dilatation_3
	Lagrange_Multiplier_Dilatation_4
	Lagrange_Multiplier_Dilatation_5
	Lagrange_Multiplier_Dilatation_6
	Lagrange_Multiplier_Deviatoric_1
	Lagrange_Multiplier_Deviatoric_2
	Lagrange_Multiplier_Deviatoric_3
	Lagrange_Multiplier_Deviatoric_4
	Lagrange_Multiplier_Deviatoric_5
	Lagrange_Multiplier_Deviatoric_6
