"""Deck writing for the accuracy, stability and skip benchmarks: nested dicts to Peridigm's YAML
grammar, and point clouds as kerf 'Text File' discretizations (x y z block volume)."""

DENSITY, BULK, SHEAR = 7800.0, 130.0e9, 78.0e9   # steel, as in the throughput benchmarks (nu = 1/4)


def yaml(tree, indent=0):
    """Nested dicts (insertion order kept) to YAML; strings are quoted, numbers written with repr."""
    out = []
    pad = "  " * indent
    for k, v in tree.items():
        if isinstance(v, dict):
            out.append("%s%s:" % (pad, k))
            out.append(yaml(v, indent + 1))
        elif isinstance(v, bool):
            out.append("%s%s: %s" % (pad, k, "true" if v else "false"))
        elif isinstance(v, str):
            out.append('%s%s: "%s"' % (pad, k, v))
        else:
            out.append("%s%s: %r" % (pad, k, v))
    text = "\n".join(x for x in out if x)
    return text + ("\n" if indent == 0 else "")


def deck(discretization, materials, blocks, bcs=None, damage=None, solver=None, output=None, extra=None):
    tree = {"Discretization": discretization, "Materials": materials}
    if damage:
        tree["Damage Models"] = damage
    tree["Blocks"] = blocks
    if bcs:
        tree["Boundary Conditions"] = bcs
    if extra:
        tree.update(extra)
    tree["Solver"] = solver
    if output:
        tree["Output"] = output
    return yaml({"Peridigm": tree})


def box(n, dx, nx=None, ny=None, nz=None, origin=(0.0, 0.0, 0.0)):
    """A PdQuickGrid box of nx x ny x nz cells of size dx (a cube n^3 when only n is given)."""
    nx, ny, nz = nx or n, ny or n, nz or n
    return {
        "Type": "PdQuickGrid",
        "NeighborhoodType": "Spherical",
        "TensorProduct3DMeshGenerator": {
            "Type": "PdQuickGrid",
            "X Origin": origin[0], "Y Origin": origin[1], "Z Origin": origin[2],
            "X Length": nx * dx, "Y Length": ny * dx, "Z Length": nz * dx,
            "Number Points X": nx, "Number Points Y": ny, "Number Points Z": nz,
        },
    }


def text_file(name):
    return {"Type": "Text File", "Input Mesh File": name}


def lattice_points(nx, ny, nz, dx, block_of):
    """Cell-centred lattice points as Text File lines; block_of(i, j, k) gives the block number."""
    v = dx ** 3
    lines = []
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                lines.append("%.17g %.17g %.17g %d %.17g" % ((i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx,
                                                             block_of(i, j, k), v))
    return "\n".join(lines) + "\n"


def material(model="Elastic", density=DENSITY, bulk=BULK, shear=SHEAR):
    m = {"Material Model": model, "Density": density, "Bulk Modulus": bulk}
    if shear is not None:
        m["Shear Modulus"] = shear
    return m


def verlet(final_time, dt=None, safety=None, initial_time=0.0):
    v = {}
    if dt:
        v["Fixed dt"] = dt
    if safety:
        v["Safety Factor"] = safety
    return {"Initial Time": initial_time, "Final Time": final_time, "Verlet": v}


def bc(kind, coordinate, value, block="block_1"):
    return {"Type": kind, "Block": block, "Coordinate": coordinate, "Value": value}


def output(name, variables, frequency=1):
    return {"Output Filename": name, "Output Frequency": frequency,
            "Output Variables": {v: True for v in variables}}


def noise(amplitude, seed=0.0):
    """A hash-like, deterministic 'random' field of x, y, z in muParser syntax (values in
    [-amplitude, amplitude]): the fractional part of a large multiple of a sine, shifted."""
    s = "sin(12345.678*x+45678.91*y+78901.23*z+%r)*43758.5453" % seed
    return "%r*(2*((%s)-floor(%s))-1)" % (amplitude, s, s)
