#!/usr/bin/env python3
"""How the spurious-oscillation index of P3 depends on its definition.

usage: oscillationStudy.py CASE [CASE ...]
For each case, the index (docs/sloshing.md) with the low-pass cut-off at
5, 10, 20 and 50 forcing frequencies, over the non-impact part of each period
(the index of the table) and over whole periods, impacts included. An ordering
of the methods that holds for every definition is not an artefact of one.
Standard library only.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpsPost  # noqa: E402

FACTORS = (5, 10, 20, 50)


def main():
    cases = sys.argv[1:]
    if not cases:
        sys.exit(__doc__)
    head = ["case"] + [f"fc {f}f, {w}" for w in ("quiet", "whole") for f in FACTORS]
    print("| " + " | ".join(head) + " |")
    print("|" + " --- |" * len(head))
    for case in cases:
        times, cols = mpsPost.read_probes(case)
        if not cols:
            print(f"| {case} | no probe data |")
            continue
        p3 = cols[mpsPost.P3]
        cells = []
        for window in (True, False):
            for f in FACTORS:
                idx = mpsPost.p3_measures(times, p3, fc_factor=f, impact_window=window)["index"]
                cells.append("-" if idx is None else f"{idx:.3f}")
        print(f"| {os.path.basename(os.path.normpath(case))} | " + " | ".join(cells) + " |")
    f0 = mpsPost.OMEGA / (2 * 3.141592653589793)
    print(f"\nf = forcing frequency {f0:.4f} Hz; quiet: outside [t_peak - {mpsPost.IMPACT_BEFORE} T, "
          f"t_peak + {mpsPost.IMPACT_AFTER} T] of each period; whole: every sample of complete periods")


if __name__ == "__main__":
    main()
