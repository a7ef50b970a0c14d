# Kerf's own gold (Volume, Horizon and Radius checked against their definitions in `check`).
# Serial and 2-rank runs differ in summation order: relative 1e-7 with floors well below each
# variable's scale (velocities ~10 m/s, force densities ~1e13 N/m^3). Proc_Num is not compared.
COORDINATES absolute 1.0E-15
TIME STEPS relative 1.0E-12
GLOBAL VARIABLES relative 1.0E-9 floor 1.0E-30
NODAL VARIABLES relative 1.0E-7
	DisplacementX relative 1.0E-7 floor 1.0E-15
	DisplacementY relative 1.0E-7 floor 1.0E-15
	DisplacementZ relative 1.0E-7 floor 1.0E-15
	VelocityX relative 1.0E-7 floor 1.0E-8
	VelocityY relative 1.0E-7 floor 1.0E-8
	VelocityZ relative 1.0E-7 floor 1.0E-8
	AccelerationX relative 1.0E-7 floor 1.0E2
	AccelerationY relative 1.0E-7 floor 1.0E2
	AccelerationZ relative 1.0E-7 floor 1.0E2
	ForceX relative 1.0E-7 floor 1.0E-6
	ForceY relative 1.0E-7 floor 1.0E-6
	ForceZ relative 1.0E-7 floor 1.0E-6
	Force_DensityX relative 1.0E-7 floor 1.0E3
	Force_DensityY relative 1.0E-7 floor 1.0E3
	Force_DensityZ relative 1.0E-7 floor 1.0E3
ELEMENT VARIABLES relative 1.0E-9
	Volume relative 1.0E-12
	Horizon relative 1.0E-12
	Radius relative 1.0E-12
	Dilatation relative 1.0E-7 floor 1.0E-12
	Weighted_Volume relative 1.0E-12
	Stored_Elastic_Energy relative 1.0E-7 floor 1.0E-15
	Element_Id absolute 0.0
	Number_Of_Neighbors absolute 0.0
	Damage absolute 1.0E-12
