#!/usr/bin/env python3
"""Renders a case's particles at one time to a PNG with ParaView.

    pvbatch renderParticles.py CASE TIME OUTPUT.png [FIELD] [--size WxH]
    (or tutorials/scripts/pvbatchRun renderParticles.py ..., which finds
    ParaView's Python modules and a display; run directly, as
    tutorials/scripts/renderParticles.py ..., the script does that itself)

CASE is a case directory with VTK/<case>.pvd (the vtkWrite function object),
TIME a time value ("latest" for the last one; the nearest written time is
used), FIELD a point array (default p; vectors are coloured by magnitude).
Fluid particles are coloured by FIELD; wall and dummy particles are grey.
"""

import glob
import os
import re
import sys

try:
    import paraview.simple  # noqa: F401
except ImportError:
    # Run by a plain python3: start again under pvbatch, through pvbatchRun.
    if __name__ == "__main__" and not os.environ.get("MPS_PVBATCH_REEXEC"):
        os.environ["MPS_PVBATCH_REEXEC"] = "1"
        run = os.path.join(os.path.dirname(os.path.abspath(__file__)), "pvbatchRun")
        os.execv(run, [run, os.path.abspath(__file__)] + sys.argv[1:])
    sys.exit("renderParticles.py: no ParaView Python modules here: run it with pvbatch or tutorials/scripts/pvbatchRun")

from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction, GetScalarBar, PVDReader, SaveScreenshot,
                             Show, Text, Threshold, UpdatePipeline)


def parse_args(argv):
    args = [a for a in argv if not a.startswith("--")]
    size = [1600, 900]
    for a in argv:
        if a.startswith("--size="):
            size = [int(v) for v in a.split("=", 1)[1].split("x")]
    if len(args) < 3:
        sys.exit(__doc__)
    return args[0], args[1], args[2], args[3] if len(args) > 3 else "p", size


def particle_spacing(case):
    """l0 from constant/particleProperties (the Gaussian splat size)."""
    try:
        text = open(os.path.join(case, "constant", "particleProperties")).read()
        return float(re.search(r"^\s*l0\s+([^;\s]+)\s*;", text, re.M).group(1))
    except (OSError, AttributeError, ValueError):
        return None


def pick_time(times, wanted):
    if wanted == "latest":
        return times[-1]
    return min(times, key=lambda t: abs(t - float(wanted)))


def particles(source, types):
    """Threshold on particleType (0 fluid, 1 wall, 2 dummy). Half-integer bounds:
    bounds equal to the defaults would be reset to the data range."""
    return Threshold(Input=source, Scalars=["POINTS", "particleType"], LowerThreshold=types[0] - 0.5,
                     UpperThreshold=types[1] + 0.5, ThresholdMethod="Between")


def show(view, source, l0):
    d = Show(source, view)
    if l0:
        d.SetRepresentationType("Point Gaussian")
        d.ShaderPreset = "Sphere"
        d.GaussianRadius = 0.5 * l0
    else:
        d.SetRepresentationType("Points")
        d.RenderPointsAsSpheres = 1
        d.PointSize = 4
    return d


def colour(display, view, field, data):
    array = data.PointData[field]
    ColorBy(display, ("POINTS", field, "Magnitude") if array.GetNumberOfComponents() > 1 else ("POINTS", field))
    lut = GetColorTransferFunction(field)
    lut.ApplyPreset("Cool to Warm", True)
    lo, hi = array.GetRange(-1 if array.GetNumberOfComponents() > 1 else 0)
    lut.RescaleTransferFunction(lo, hi if hi > lo else lo + 1.0)
    display.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = field + (" [Pa]" if field == "p" else "")
    bar.ComponentTitle = "|%s|" % field if array.GetNumberOfComponents() > 1 else ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.TitleFontSize = bar.LabelFontSize = 20
    bar.ScalarBarLength = 0.6
    bar.RangeLabelFormat = "%-.4g"
    bar.WindowLocation = "Any Location"
    bar.Position = [0.88, 0.2]


def frame(view, source, size):
    """2D parallel view fitted to the particles, with room for the colour bar."""
    x0, x1, y0, y1, _, _ = source.GetDataInformation().GetBounds()
    cx, cy = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
    aspect = float(size[0]) / size[1]
    view.InteractionMode = "2D"
    view.CameraParallelProjection = 1
    view.CameraFocalPoint = [cx + 0.06 * (x1 - x0), cy, 0]
    view.CameraPosition = [cx + 0.06 * (x1 - x0), cy, 10]
    view.CameraViewUp = [0, 1, 0]
    view.CameraParallelScale = 0.6 * max(y1 - y0, 1.15 * (x1 - x0) / aspect)


def main():
    case, wanted, png, field, size = parse_args(sys.argv[1:])
    pvd = sorted(glob.glob(os.path.join(case, "VTK", "*.pvd")))
    if not pvd:
        sys.exit("renderParticles: no VTK/*.pvd in %s (add a vtkWrite function object to system/controlDict)" % case)
    reader = PVDReader(FileName=pvd[0])
    times = reader.TimestepValues
    times = list(times) if hasattr(times, "__len__") else [times]  # one time step comes as a float
    t = pick_time(times, wanted)
    UpdatePipeline(time=t, proxy=reader)
    if field not in reader.PointData.keys():
        sys.exit("renderParticles: no point array '%s'; arrays: %s" % (field, ", ".join(reader.PointData.keys())))

    view = CreateView("RenderView")
    view.ViewSize = size
    view.ViewTime = t
    view.OrientationAxesVisibility = 0
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    l0 = particle_spacing(case)

    walls = show(view, particles(reader, (1, 2)), l0)
    walls.AmbientColor = walls.DiffuseColor = [0.55, 0.55, 0.55]
    fluid = particles(reader, (0, 0))
    UpdatePipeline(time=t, proxy=fluid)
    colour(show(view, fluid, l0), view, field, fluid)

    label = Text(Text="t = %g s" % t)
    ld = Show(label, view)
    ld.Color = [0, 0, 0]
    ld.FontSize = 24
    ld.WindowLocation = "Upper Left Corner"

    frame(view, reader, size)
    SaveScreenshot(png, view, ImageResolution=size)
    print("renderParticles: %s at t = %g coloured by %s -> %s" % (pvd[0], t, field, png))


if __name__ == "__main__":
    main()
