"""Opens Kerf's Exodus outputs in ParaView itself (pvpython) and checks what a user would see.

usage: pvpython check_outputs.py FILE POINTS STEPS NODAL ELEMENT GLOBAL [--picture PNG ELEMENT_VAR]
  POINTS, STEPS: expected point count and number of time steps;
  NODAL, ELEMENT, GLOBAL: comma-separated variable names ParaView must show ('-' for none);
  nodal vectors are named without their X/Y/Z suffix, as ParaView shows them.
  --picture renders the last time step, warped by Displacement and coloured by ELEMENT_VAR
  (range 0..1, for Damage).
Exit 0 when everything matches; 1 with a line per mismatch otherwise.
"""
import os
import sys

from paraview.simple import (ColorBy, ExodusIIReader, GetActiveView, GetColorTransferFunction, Render, ResetCamera,
                             SaveScreenshot, Show, WarpByVector)


def names(arg):
    return [] if arg == "-" else arg.split(",")


def render_picture(path, png, colour):
    """The last time step, warped by Displacement, points coloured by an element variable."""
    reader = ExodusIIReader(FileName=[path])
    reader.ElementVariables = [colour]
    reader.PointVariables = ["Displacement"]
    warp = WarpByVector(Input=reader, Vectors=["POINTS", "Displacement"])
    display = Show(warp)
    view = GetActiveView()
    last = reader.TimestepValues[-1]
    view.ViewTime = last
    warp.UpdatePipeline(last)
    display.SetRepresentationType("Points")
    display.PointSize = 3
    ColorBy(display, ("CELLS", colour))
    GetColorTransferFunction(colour).RescaleTransferFunction(0.0, 1.0)
    display.SetScalarBarVisibility(view, True)
    ResetCamera(view)
    Render(view)
    SaveScreenshot(png, view, ImageResolution=[900, 900])
    print("picture: %s" % png)


def main(argv):
    path, points, steps = argv[1], int(argv[2]), int(argv[3])
    want = {"point": names(argv[4]), "cell": names(argv[5]), "field": names(argv[6])}
    if "--picture" in argv:
        k = argv.index("--picture")
        render_picture(path, argv[k + 1], argv[k + 2])
    reader = ExodusIIReader(FileName=[path])  # ParaView's Exodus reader, as a user's "Open" picks it
    reader.PointVariables = reader.PointVariables.Available
    reader.ElementVariables = reader.ElementVariables.Available
    reader.GlobalVariables = reader.GlobalVariables.Available
    times = list(reader.TimestepValues) if reader.TimestepValues else []
    reader.UpdatePipeline(times[-1] if times else 0.0)
    info = reader.GetDataInformation()
    problems = []
    if info.GetNumberOfPoints() != points:
        problems.append("points: ParaView shows %d, expected %d" % (info.GetNumberOfPoints(), points))
    if len(times) != steps:
        problems.append("time steps: ParaView shows %d, expected %d" % (len(times), steps))
    shown = {"point": list(reader.PointData.keys()), "cell": list(reader.CellData.keys()),
             "field": list(reader.FieldData.keys())}
    for kind, wanted in want.items():
        for name in wanted:
            if name not in shown[kind]:
                problems.append("%s variable %s missing (ParaView shows %s)" % (kind, name, shown[kind]))
    for p in problems:
        print("%s: %s" % (path, p))
    if not problems:
        print("%s: ParaView shows %d points, %d time steps and every expected variable" % (path, points, len(times)))
    return 1 if problems else 0


if __name__ == "__main__":
    code = main(sys.argv)
    sys.stdout.flush()
    # Leave without ParaView's teardown, which under Xvfb dies on a GLX context error after
    # rendering and would turn a pass into a failure.
    os._exit(code)
