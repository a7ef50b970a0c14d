# Kerf's own gold (accepted after the `check` expectations held). Serial runs reproduce it bit for
# bit; a 2-rank run sums in another order, and fragmentation amplifies those last bits: 1e-10
# relative when the first points fail (t = 67 us), 1e-5 by the end. The tolerances below are
# loose enough for that chaos and still far below what a parallel error (a missing ghost, a lost
# bond) produces.
COORDINATES absolute 0.0
TIME STEPS absolute 1.0E-20
GLOBAL VARIABLES relative 1.0E-4 floor 1.0E-9
NODAL VARIABLES relative 1.0E-3
	DisplacementX  relative 1.0E-3 floor 1.0E-9
	DisplacementY  relative 1.0E-3 floor 1.0E-9
	DisplacementZ  relative 1.0E-3 floor 1.0E-9
ELEMENT VARIABLES relative 1.0E-3
	Ductile_Damage              relative 1.0E-3 floor 1.0E-6
	Damage_Initiation           relative 1.0E-3 floor 1.0E-6
	Damage                      relative 1.0E-3 floor 1.0E-6
	Equivalent_Plastic_Strain   relative 1.0E-3 floor 1.0E-8
	Temperature                 relative 1.0E-4 floor 1.0E-3
