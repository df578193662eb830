#!/usr/bin/env python3
"""Accuracy against cost for the dam break (see Allrun): reads cases/*/log.mpsSloshingFoam
and the front files, writes cost.csv and cost.png."""
import glob
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "koshizukaOka2D"))
import plotFront  # noqa: E402  (it makes sure this Python has matplotlib)

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def log_figures(case):
    text = open(os.path.join(case, "log.mpsSloshingFoam")).read()
    if not re.search(r"^End$", text, re.M):
        print(f"plotCost.py: skipping {os.path.basename(case)}: its run did not finish (see its log.mpsSloshingFoam)")
        return None
    wall = float(re.search(r"WallTime = ([0-9.eE+-]+) s", text).group(1))
    steps, iters = re.search(r"Steps (\d+), mean PPE iterations ([0-9.eE+-]+)", text).groups()
    solve = float(re.search(r"PPE solve\s+([0-9.]+)", text).group(1))
    nfluid = int(re.search(r"Particles: (\d+) fluid", text).group(1))
    return wall, int(steps), float(iters), solve, nfluid


def main():
    Te, Ze = plotFront.experiment()
    rows = []
    for case in sorted(glob.glob(os.path.join(HERE, "cases", "*"))):
        if not os.path.exists(os.path.join(case, "log.mpsSloshingFoam")):
            continue
        figures = log_figures(case)
        if figures is None:
            continue
        wall, steps, iters, solve, nfluid = figures
        T, Z = plotFront.front(case)
        rows.append((os.path.basename(case), nfluid, steps, wall, solve, iters, plotFront.rms(T, Z, Te, Ze)))
    with open(os.path.join(HERE, "cost.csv"), "w") as f:
        f.write("case,fluidParticles,steps,wallTime_s,ppeSolve_s,meanPPEIterations,frontRMS\n")
        for r in rows:
            f.write("%s,%d,%d,%.2f,%.2f,%.1f,%.3f\n" % r)
    for r in rows:
        print("%-28s %6d fluid %5d steps %8.1f s wall %8.1f s solve %6.1f it  RMS %.3f" % r)
    res = sorted([r for r in rows if r[0].startswith("L")], key=lambda r: r[1])
    sol = [r for r in rows if r[0].startswith("solver")]
    if not res or not sol:
        sys.exit("plotCost.py: no finished spacing or solver cases in " + os.path.join(HERE, "cases") +
                 ": run ./Allrun first")
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    a.plot([r[3] for r in res], [r[6] for r in res], "o-")
    for r in res:
        a.annotate("l0 = L/%s\n%d particles" % (r[0][1:], r[1]), (r[3], r[6]), fontsize=7)
    a.set_xscale("log")
    a.set_ylim(0, 1.2 * max(r[6] for r in res))  # from zero: the spread is small next to the error itself
    a.set_xlabel("wall time (s), 2 cores")
    a.set_ylabel("surge front RMS error, Z, T <= 2.8")
    a.set_title("Dam break, MPS-MST-MFS: accuracy against cost")
    a.grid(alpha=0.3)
    names = [r[0].replace("solver-", "").replace("-", "\n") for r in sol]
    b.bar(names, [1000 * r[3] / r[2] for r in sol], label="whole step")
    b.bar(names, [1000 * r[4] / r[2] for r in sol], label="PPE solve")
    b.tick_params(axis="x", labelsize=8)
    b.set_ylabel("ms per step (l0 = L/40)")
    b.set_title("Pressure solvers")
    b.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "cost.png"), dpi=120)
    print("wrote cost.png and cost.csv")


if __name__ == "__main__":
    main()
