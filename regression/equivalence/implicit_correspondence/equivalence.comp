# Newmark (Implicit, 10 ns) against Verlet (5 ns) on a yielding, ringing correspondence box: the
# two agree within their time-stepping error, about 1e-3 of each variable's scale here
# (displacements ~2e-5 m, velocities ~10 m/s, plastic strain ~5e-3, stress ~1e8 Pa); with the
# Newmark velocity not restored after the rate-form evaluations they differ by 40 %.
# Von_Mises_Stress is left out: Verlet's initial record holds the stress after one step's rate.
COORDINATES absolute 0.0
TIME STEPS relative 1.0E-12
GLOBAL VARIABLES relative 2.0E-2 floor 1.0E-6
NODAL VARIABLES absolute 1.0E-7
	DisplacementX absolute 5.0E-8
	DisplacementY absolute 5.0E-8
	DisplacementZ absolute 5.0E-8
	VelocityX absolute 0.1
	VelocityY absolute 0.1
	VelocityZ absolute 0.1
ELEMENT VARIABLES absolute 1.0E-4
	Equivalent_Plastic_Strain absolute 1.0E-4
