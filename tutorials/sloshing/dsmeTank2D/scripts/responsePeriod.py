#!/usr/bin/env python3
"""Response period of the free surface at the walls, against the forcing.

usage: responsePeriod.py CASE [tStart]
Reads CASE/postProcessing/wallGauges/*/height.dat (interfaceHeight) and, for
each gauge, takes the mean interval between up-crossings of the mean level
after tStart (default 3 s, past the start-up), crossings closer than half a
period being one. Needs at least 2 forcing periods of data after tStart.
"""
import glob
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpsPost  # noqa: E402

mpsPost.use_python_with("numpy")
import numpy as np  # noqa: E402

FORCING_PERIOD = 2 * np.pi / 5.8215
MIN_PERIODS = 2


def fail(message):
    sys.exit("responsePeriod.py: " + message)


def read_gauges(case):
    files = sorted(glob.glob(os.path.join(case, "postProcessing", "wallGauges", "*", "height.dat")))
    if not files:
        fail(f"no {case}/postProcessing/wallGauges/<time>/height.dat: run the case first "
             "(it needs the wallGauges interfaceHeight function object of system/controlDict)")
    data = np.loadtxt(files[0], comments="#", ndmin=2)
    if data.shape[0] < 2 or data.shape[1] < 2:
        fail(f"{files[0]} has no gauge data")
    return data


def up_crossings(t, h):
    """Up-crossings of the mean level, those closer than half a period being one."""
    tt = np.linspace(t[0], t[-1], 40000)
    hh = np.interp(tt, t, h)
    hh -= hh.mean()
    crossings = []
    for x in tt[np.where((hh[:-1] < 0) & (hh[1:] >= 0))[0]]:
        if not crossings or x - crossings[-1] > 0.5 * FORCING_PERIOD:
            crossings.append(x)
    return crossings


def main():
    if len(sys.argv) < 2 or sys.argv[1] in ("-h", "-help", "--help"):
        sys.exit(__doc__)
    case = sys.argv[1]
    t_start = float(sys.argv[2]) if len(sys.argv) > 2 else 3.0
    data = read_gauges(case)
    t = data[:, 0]
    keep = t > t_start
    span = t[keep][-1] - t[keep][0] if keep.sum() > 1 else 0.0
    if span < MIN_PERIODS * FORCING_PERIOD:
        fail(f"case {case} has only {t[-1] - t[0]:.3g} s of data (t = {t[0]:.3g} to {t[-1]:.3g} s), "
             f"{max(span, 0):.3g} s of it after tStart = {t_start:g} s; the response period needs at least "
             f"{MIN_PERIODS} periods ({MIN_PERIODS * FORCING_PERIOD:.3g} s) after tStart. "
             "Run the case longer or give an earlier tStart.")
    for col in range(1, data.shape[1]):
        crossings = up_crossings(t[keep], data[keep, col])
        if len(crossings) < 2:
            print(f"gauge {col - 1}: fewer than two up-crossings after {t_start:g} s: no period")
            continue
        period = np.diff(crossings).mean()
        print(f"gauge {col - 1}: {len(crossings) - 1} periods, mean {period:.4f} s, forcing {FORCING_PERIOD:.4f} s, "
              f"difference {100 * (period - FORCING_PERIOD) / FORCING_PERIOD:+.2f} %")


if __name__ == "__main__":
    main()
