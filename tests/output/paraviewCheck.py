"""What ParaView itself reads from a case, for paraviewTest (run with pvbatch).

    pvbatch paraviewCheck.py probe OUT.txt         ParaView is usable
    pvbatch paraviewCheck.py series CASE OUT.txt   time steps, arrays and ranges of VTK/<case>.pvd
    pvbatch paraviewCheck.py image PNG OUT.txt     size and colours of a rendered picture

Writes plain lines the C++ test parses; floats are Python reprs (exact).
"""

import glob
import sys

from paraview.simple import PVDReader, Threshold, UpdatePipeline


def series(case):
    reader = PVDReader(FileName=glob.glob(case + "/VTK/*.pvd")[0])
    times = reader.TimestepValues
    times = list(times) if hasattr(times, "__len__") else [times]
    lines = []
    fluid = Threshold(Input=reader, Scalars=["POINTS", "particleType"], LowerThreshold=-0.5, UpperThreshold=0.5,
                      ThresholdMethod="Between")
    for t in times:
        UpdatePipeline(time=t, proxy=reader)
        info = reader.GetDataInformation()
        lines.append("time %r points %d cells %d" % (t, info.GetNumberOfPoints(), info.GetNumberOfCells()))
        for name in reader.PointData.keys():
            a = reader.PointData[name]
            for c in range(a.GetNumberOfComponents()):
                lo, hi = a.GetRange(c)
                lines.append("array %r %s %d %r %r" % (t, name, c, lo, hi))
        UpdatePipeline(time=t, proxy=fluid)
        lines.append("fluid %r %d" % (t, fluid.GetDataInformation().GetNumberOfPoints()))
    return lines


def image(png):
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    r = vtkPNGReader()
    r.SetFileName(png)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    px = vtk_to_numpy(img.GetPointData().GetScalars())[:, :3].astype(int)
    colours = len({tuple(p) for p in px[::7]})
    red = int(((px[:, 0] > 150) & (px[:, 1] < 110) & (px[:, 2] < 110)).sum())
    blue = int(((px[:, 2] > 150) & (px[:, 0] < 110)).sum())
    grey = int(((abs(px[:, 0] - px[:, 1]) < 8) & (abs(px[:, 1] - px[:, 2]) < 8) & (px[:, 0] > 60) & (px[:, 0] < 200)).sum())
    return ["image %d %d colours %d red %d blue %d grey %d" % (w, h, colours, red, blue, grey)]


def main():
    mode, out = sys.argv[1], sys.argv[-1]
    lines = ["ok"] if mode == "probe" else series(sys.argv[2]) if mode == "series" else image(sys.argv[2])
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
