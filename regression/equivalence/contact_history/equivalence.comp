# The same scene with two contact-search schedules and a history per contact pair (as
# contact_search/, whose tolerances these are): every force is the same sum over the same pairs
# with the same slips in the same order, so the outputs agree exactly (tolerances 1e-12 of each scale:
# displacements ~1e-3 m, velocities ~100 m/s, forces ~1e3 N, contact force densities ~1e12 N/m^3).
COORDINATES absolute 0.0
TIME STEPS relative 1.0E-14
GLOBAL VARIABLES relative 1.0E-12 floor 1.0E-6
NODAL VARIABLES absolute 1.0E-15
	DisplacementX absolute 1.0E-15
	DisplacementY absolute 1.0E-15
	DisplacementZ absolute 1.0E-15
	VelocityX absolute 1.0E-10
	VelocityY absolute 1.0E-10
	VelocityZ absolute 1.0E-10
	ForceX absolute 1.0E-9
	ForceY absolute 1.0E-9
	ForceZ absolute 1.0E-9
	Contact_Force_DensityX absolute 1.0
	Contact_Force_DensityY absolute 1.0
	Contact_Force_DensityZ absolute 1.0
ELEMENT VARIABLES absolute 0.0
	Damage absolute 1.0E-15
