#!/usr/bin/env python3
"""Surge front of the dam break against Koshizuka & Oka (1996).

usage: plotFront.py OUTPUT.png CASE [CASE ...]
Reads CASE/postProcessing/front/<t0>/front.dat (written by the surgeFront
function object) and validation/koshizukaOka1996_front.csv; prints, per case,
the RMS difference of Z over the experimental points with T <= 2.8, and plots.
"""
import csv
import glob
import os
import sys


sys.path.insert(0, os.path.join(os.environ.get("MPS_PROJECT_DIR") or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."), "tutorials", "scripts"))
from mpsPython import use_python_with  # noqa: E402


use_python_with("matplotlib")
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
T_MAX = 2.8


def experiment():
    rows = [r for r in open(os.path.join(HERE, "validation", "koshizukaOka1996_front.csv")) if not r.startswith("#")]
    data = list(csv.reader(rows))[1:]
    return [float(r[0]) for r in data], [float(r[1]) for r in data]


def front(case):
    files = sorted(glob.glob(os.path.join(case, "postProcessing", "front", "*", "front.dat")))
    if not files:
        sys.exit(f"plotFront: no postProcessing/front/*/front.dat in {case}")
    T, Z = [], []
    for line in open(files[0]):
        if line.startswith("#"):
            continue
        cols = line.split()
        Z.append(float(cols[2]))
        T.append(float(cols[3]))
    if not T or T[-1] < T_MAX:
        sys.exit(f"plotFront: case {case} reaches only T = {T[-1] if T else 0:.3g} ({files[0]}); "
                 f"the front RMS needs T up to {T_MAX}: run the case longer (endTime)")
    return T, Z


def interpolate(T, Z, t):
    for k in range(1, len(T)):
        if T[k] >= t:
            w = (t - T[k - 1]) / (T[k] - T[k - 1])
            return Z[k - 1] + w * (Z[k] - Z[k - 1])
    return Z[-1]


def rms(T, Z, Te, Ze):
    pts = [(t, z) for t, z in zip(Te, Ze) if t <= T_MAX]
    return (sum((interpolate(T, Z, t) - z) ** 2 for t, z in pts) / len(pts)) ** 0.5


def main():
    if len(sys.argv) < 3 or sys.argv[1].startswith("-"):
        sys.exit(__doc__)
    out, cases = sys.argv[1], sys.argv[2:]
    Te, Ze = experiment()
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.plot(Te, Ze, "ko", label="Koshizuka & Oka (1996), experiment")
    for case in cases:
        T, Z = front(case)
        r = rms(T, Z, Te, Ze)
        name = os.path.basename(os.path.normpath(case))
        print(f"{name}: RMS(Z - Z_exp) over T <= {T_MAX} = {r:.3f}")
        ax.plot(T, Z, label=f"{name} (RMS {r:.2f})")
    ax.set_xlabel(r"$T = t\sqrt{2g/L}$")
    ax.set_ylabel(r"$Z = z/L$")
    ax.set_xlim(0, 3.5)
    ax.set_ylim(1, 4.2)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title("Dam break: surge front")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
