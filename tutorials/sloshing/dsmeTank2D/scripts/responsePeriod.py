"""Response period of the free surface at the walls, against the forcing.

usage: responsePeriod.py CASE [tStart]
Reads CASE/postProcessing/wallGauges/*/height.dat (interfaceHeight) and, for
each gauge, takes the mean interval between up-crossings of the mean level
after tStart (default 3 s, past the start-up), crossings closer than half a
period being one.
"""
import glob
import sys

import numpy as np

FORCING_PERIOD = 2 * np.pi / 5.8215


def main():
    case = sys.argv[1]
    t_start = float(sys.argv[2]) if len(sys.argv) > 2 else 3.0
    data = np.loadtxt(sorted(glob.glob(f"{case}/postProcessing/wallGauges/*/height.dat"))[0], comments="#")
    t = data[:, 0]
    keep = t > t_start
    for col in range(1, data.shape[1]):
        tt = np.linspace(t[keep][0], t[keep][-1], 40000)
        h = np.interp(tt, t[keep], data[keep, col])
        h -= h.mean()
        ups = tt[np.where((h[:-1] < 0) & (h[1:] >= 0))[0]]
        crossings = [ups[0]]
        for x in ups[1:]:
            if x - crossings[-1] > 0.5 * FORCING_PERIOD:
                crossings.append(x)
        period = np.diff(crossings).mean()
        print(f"gauge {col - 1}: {len(crossings) - 1} periods, mean {period:.4f} s, forcing {FORCING_PERIOD:.4f} s, "
              f"difference {100 * (period - FORCING_PERIOD) / FORCING_PERIOD:+.2f} %")


if __name__ == "__main__":
    main()
