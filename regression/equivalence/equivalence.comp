# Different discretizations of the same body: the points agree to the last bits (hex centroids
# come from Peridigm's 24-tetrahedron formula), so the answers agree to round-off. Absolute
# tolerances about 1e-9 of each variable's scale in this scene (displacements ~1e-6 m,
# velocities ~1 m/s, forces ~10 N, dilatations ~1e-4, energies ~1e-6 J).
COORDINATES absolute 1.0E-15
TIME STEPS relative 1.0E-12
GLOBAL VARIABLES relative 1.0E-9 floor 1.0E-30
NODAL VARIABLES absolute 1.0E-9
	DisplacementX absolute 1.0E-15
	DisplacementY absolute 1.0E-15
	DisplacementZ absolute 1.0E-15
	VelocityX absolute 1.0E-9
	VelocityY absolute 1.0E-9
	VelocityZ absolute 1.0E-9
	ForceX absolute 1.0E-8
	ForceY absolute 1.0E-8
	ForceZ absolute 1.0E-8
ELEMENT VARIABLES relative 1.0E-9
	Dilatation absolute 1.0E-13
	Weighted_Volume relative 1.0E-9
	Number_Of_Neighbors absolute 0.0
	Stored_Elastic_Energy absolute 1.0E-15
