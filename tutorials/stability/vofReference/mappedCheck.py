#!/usr/bin/env python3
"""Check a 2 mm case's mapped start against the 4 mm run it came from: the
water's area and centroid (tank frame) must agree, to 1 % and 2 mm. A map
taken from a mesh in another pose puts the water a sway amplitude off, and
the fine run then starts with a void at one wall (docs/stability.md,
"Session 33").

    mappedCheck.py SOURCE_CASE FINE_CASE TIME
"""
import importlib.util
import math
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
spec = importlib.util.spec_from_file_location("maxWaterSpeed", os.path.join(here, "maxWaterSpeed.py"))
mws = importlib.util.module_from_spec(spec)
spec.loader.exec_module(mws)


def water(case, time):
    """Area (m^2) and centroid (m) of the water, cells of a uniform blockMesh."""
    path = os.path.join(case, time, "alpha.water")
    if not os.path.isfile(path):
        sys.exit(f"mappedCheck.py: {path} not found")
    alpha = mws.internal_field(path, False)
    if alpha is None:
        sys.exit(f"mappedCheck.py: {path} has no nonuniform internalField (write it ascii, uncompressed)")
    return mws.water_extent(alpha)


def main(source, fine, time):
    a0, x0, y0 = water(source, time)
    a1, x1, y1 = water(fine, time)
    print(f"water at t = {time}: area {a0:.5f} / {a1:.5f} m^2, centroid ({x0:.4f}, {y0:.4f}) / ({x1:.4f}, {y1:.4f}) m")
    if abs(a1 - a0) > 0.01 * a0 or math.hypot(x1 - x0, y1 - y0) > 0.002:
        sys.exit(f"mappedCheck.py: the mapped water in {fine}/{time} is not the source's: "
                 "the meshes were in different poses while mapping")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
