# Serial and parallel runs of the same deck must agree to round-off. Summation order differs
# between partitions, and the dynamics amplify the last bits a little over the run: relative
# 1e-7 with floors well below each variable's scale. (cubes_damped, and cubes_stick through a link
# to this file: the cubes barely change volume
# away from the impact, where the dilatation is round-off of 0, so its floor is 1e-12; and 1e-7
# relative, as the displacements: the impact amplifies the last bits.)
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
	ForceX         relative 1.0E-7 floor 1.0E-8
	ForceY         relative 1.0E-7 floor 1.0E-8
	ForceZ         relative 1.0E-7 floor 1.0E-8
ELEMENT VARIABLES relative 1.0E-9
	Dilatation            relative 1.0E-7 floor 1.0E-12
	Stored_Elastic_Energy relative 1.0E-9 floor 1.0E-20
