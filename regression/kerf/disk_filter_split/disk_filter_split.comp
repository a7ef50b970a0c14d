# Kerf's own gold (checked against the analytic expectation in `check` before it was accepted).
COORDINATES absolute 1.0E-15
TIME STEPS relative 1.0E-12
GLOBAL VARIABLES relative 1.0E-10 floor 1.0E-30
NODAL VARIABLES relative 1.0E-10 floor 1.0E-20
ELEMENT VARIABLES relative 1.0E-10 floor 1.0E-20
