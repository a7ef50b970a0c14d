# Fracture: which bond breaks first depends on the last bits, so the gold is compared through
# aggregate quantities only (energies at every record), serially.
TIME STEPS relative 1.0E-12
GLOBAL VARIABLES relative 1.0E-3
