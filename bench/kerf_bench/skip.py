"""i. Skip what a scene does not need: the same elastic scene (46^3 box, LPS, 20 Verlet steps)
run plain and with one addition at a time; the summary gives each one's cost in time and
memory relative to plain (contact included: self contact on a body whose close pairs are all
bonded, so nothing touches)."""
from . import core

N, STEPS, DT = 46, 20, 5.0e-8
ALL_VARIABLES = ["Displacement", "Velocity", "Acceleration", "Force", "Force_Density", "Damage", "Dilatation",
                 "Weighted_Volume", "Number_Of_Neighbors", "Volume", "Horizon", "Radius", "Element_Id", "Proc_Num",
                 "Stored_Elastic_Energy", "Global_Kinetic_Energy", "Global_Strain_Energy"]


def base(damage=False):
    return core.make_deck(N, 3.015, material="Elastic", damage=damage, steps=STEPS, dt=DT, output=False)


def with_unused_damage_model():
    """Critical Stretch declared under Damage Models but assigned to no block (truly unused)."""
    text = base(False)
    return text.replace("  Blocks:\n", "  Damage Models:\n    Unused:\n      Damage Model: \"Critical Stretch\"\n"
                                       "      Critical Stretch: 0.01\n  Blocks:\n", 1)


def with_huge_critical_stretch():
    """Critical Stretch assigned to the block, with a critical stretch nothing reaches (its check runs)."""
    return base(True).replace("Critical Stretch: %r" % core.CRITICAL_STRETCH, "Critical Stretch: 1000.0")


def with_output(variables, frequency):
    out = ["  Output:", '    Output Filename: "box"', "    Output Frequency: %d" % frequency, "    Output Variables:"]
    out += ["      %s: true" % v for v in variables]
    return base(False) + "\n".join(out) + "\n"


def with_contact():
    """Self contact on the box: every pair within the search radius is bonded, so nothing touches;
    the cost is the pair search and the per-step check of how far points moved."""
    return base(False).replace("  Solver:\n", "  Contact:\n    Search Radius: 0.001\n    Search Frequency: 100\n"
                                              "    Models:\n      Contact Model:\n        Contact Model: \"Short Range Force\"\n"
                                              "        Contact Radius: 0.0005\n        Spring Constant: 1.0e12\n"
                                              "    Interactions:\n      Self Contact:\n        Contact Model: \"Contact Model\"\n"
                                              "  Solver:\n", 1)


CASES = [
    ("plain", "plain: LPS, no damage model, no output", base),
    ("damage_unassigned", "a damage model declared under Damage Models, assigned to no block (truly unused)",
     with_unused_damage_model),
    ("damage_huge_stretch", "Critical Stretch assigned, critical stretch 1000 (used: its check runs, nothing breaks)",
     with_huge_critical_stretch),
    ("output_displacement_end", "output: Displacement only, one record at the end (frequency %d)" % STEPS,
     lambda: with_output(["Displacement"], STEPS)),
    ("output_all_end", "output: all %d variables, one record at the end" % len(ALL_VARIABLES),
     lambda: with_output(ALL_VARIABLES, STEPS)),
    ("output_all_every5", "output: all %d variables every 5 steps (5 records)" % len(ALL_VARIABLES),
     lambda: with_output(ALL_VARIABLES, 5)),
    ("contact_never_touching", "contact (self contact) on a body whose pairs are all bonded: nothing ever touches",
     with_contact),
]


def run(runner, cfg):
    rows = []
    for rep in range(1, cfg.repeat + 1):
        for case, _, make in CASES:
            rows.extend(runner.runs("i", case, make(), ranks=1, repeat=rep, extra={"horizon_over_dx": 3.015}))
    return {"rows": rows}
