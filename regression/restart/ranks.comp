# A run resumed on another rank count against an uninterrupted one: they agree to round-off, as
# serial and parallel runs do (../consistency/consistency.comp), but this fragmenting ring
# amplifies the last bits more: dilatations of 1e-6 (against 1e-3 where the ring stretches)
# differ by 3e-9 relative between 1 and 2 ranks, restart or not.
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
ELEMENT VARIABLES relative 1.0E-9
	Dilatation            relative 1.0E-7 floor 1.0E-12
	Damage                absolute 0.0
	Number_Of_Neighbors   absolute 0.0
