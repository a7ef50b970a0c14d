# Bit for bit: a resumed run on the same rank count must equal the uninterrupted one exactly.
COORDINATES absolute 0.0
TIME STEPS absolute 0.0
GLOBAL VARIABLES absolute 0.0
NODAL VARIABLES absolute 0.0
ELEMENT VARIABLES absolute 0.0
