#!/usr/bin/env python3
"""mpsBenchmark's table: one line per run, then CSV, Markdown and the scaling plot.

    benchmark.py --header             the column heads of the lines
    benchmark.py --line CASE          one run's line, from CASE/log.mpsSloshingFoam
    benchmark.py --summary cases --out results
"""
import argparse
import csv
import math
import os
import re
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.environ.get("MPS_PROJECT_DIR", os.path.join(here, "..", "..")), "tutorials", "scripts"))
from mpsPython import use_python_with  # noqa: E402

STAGES = ["neighbour search", "tank motion", "viscosity", "explicit step", "collision", "number density",
          "free surface", "PPE assembly", "PPE solve", "correction", "output"]
COLUMNS = (["case", "solver", "threads", "particles", "steps", "wall_s", "ms_per_step", "particle_steps_per_s"] +
           ["ms_" + s.replace(" ", "_") for s in STAGES] +
           ["ppe_iterations", "amg_setups", "amg_setup_s", "amg_cg_s", "peak_MB", "bytes_per_particle"])


def parse(case):
    """The figures of one run's log (None when it did not finish)."""
    log = os.path.join(case, "log.mpsSloshingFoam")
    if not os.path.exists(log):
        return None
    name = os.path.basename(case.rstrip("/"))
    row = {"case": name.rsplit("-", 1)[0] if not name.startswith("threads") else "dsme004",
           "solver": name.split("-")[-1] if not name.startswith("threads") else "BoomerAMG"}
    if name.startswith("scaling"):
        row["case"] = "scaling"
    text = open(log, errors="replace").read()
    m = re.search(r"^Particles: .*\((\d+) in all\)", text, re.M)
    row["particles"] = int(m.group(1)) if m else 0
    for s in STAGES:
        m = re.search(r"^ +%s +([0-9.]+) +[0-9.]+ +\d+ +([0-9.]+)$" % re.escape(s), text, re.M)
        row["ms_" + s.replace(" ", "_")] = float(m.group(2)) if m else float("nan")
    m = re.search(r"^ +total +([0-9.]+) +([0-9.]+)$", text, re.M)
    row["ms_per_step"] = float(m.group(2)) if m else float("nan")
    m = re.search(r"^Steps (\d+), mean PPE iterations ([0-9.eE+-]+)", text, re.M)
    if not m:
        return None
    row["steps"], row["ppe_iterations"] = int(m.group(1)), float(m.group(2))
    m = re.search(r"^BoomerAMG: (\d+) hierarchy setups, ([0-9.eE+-]+) s setup, ([0-9.eE+-]+) s CG solve", text, re.M)
    row["amg_setups"], row["amg_setup_s"], row["amg_cg_s"] = (int(m.group(1)), float(m.group(2)),
                                                              float(m.group(3))) if m else (0, 0.0, 0.0)
    m = re.search(r"^Peak memory = ([0-9.eE+-]+) MB \(([0-9.eE+-]+) bytes per particle\), threads (\d+)", text, re.M)
    row["peak_MB"], row["bytes_per_particle"], row["threads"] = (float(m.group(1)), float(m.group(2)),
                                                                 int(m.group(3))) if m else (0, 0, 0)
    m = re.findall(r"^WallTime = ([0-9.eE+-]+) s", text, re.M)
    row["wall_s"] = float(m[-1]) if m else float("nan")
    step_s = row["ms_per_step"] / 1e3
    row["particle_steps_per_s"] = row["particles"] / step_s if step_s > 0 else float("nan")
    return row


def line(row):
    if row is None:
        return "(no result)"
    return ("%-10s %-10s %2d %9d %6d %9.1f %9.2f %11.3g %8.2f %8.2f %8.2f %8.2f %7.1f %8.0f %6.0f" %
            (row["case"], row["solver"], row["threads"], row["particles"], row["steps"], row["wall_s"],
             row["ms_per_step"], row["particle_steps_per_s"], row["ms_neighbour_search"], row["ms_PPE_assembly"],
             row["ms_PPE_solve"], row["ms_free_surface"], row["ppe_iterations"], row["bytes_per_particle"],
             row["peak_MB"]))


HEADER = ("%-10s %-10s %2s %9s %6s %9s %9s %11s %8s %8s %8s %8s %7s %8s %6s" %
          ("case", "solver", "th", "particles", "steps", "wall s", "ms/step", "ptcl-step/s", "neighb", "assembly",
           "PPEsolve", "freeSurf", "PPE it", "B/ptcl", "MB"))


def fit_exponent(ns, ts):
    """Least-squares slope of log t against log N."""
    pts = [(math.log(n), math.log(t)) for n, t in zip(ns, ts) if n > 0 and t > 0]
    if len(pts) < 2:
        return float("nan")
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx if sxx > 0 else float("nan")


def summary(cases, out):
    rows = [r for r in (parse(os.path.join(cases, d)) for d in sorted(os.listdir(cases))) if r]
    rows.sort(key=lambda r: (r["case"], r["particles"], r["solver"], r["threads"]))
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "benchmark.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in COLUMNS})
    md = ["| case | p solver | threads | particles | steps | ms/step | particle-steps/s | neighbour search | "
          "PPE assembly | PPE solve | free surface | PPE iterations/step | AMG setups | peak memory (B/particle) |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        md.append("| %s | %s | %d | %d | %d | %.2f | %.3g | %.2f | %.2f | %.2f | %.2f | %.1f | %d | %.0f |" % (
            r["case"], r["solver"], r["threads"], r["particles"], r["steps"], r["ms_per_step"],
            r["particle_steps_per_s"], r["ms_neighbour_search"], r["ms_PPE_assembly"], r["ms_PPE_solve"],
            r["ms_free_surface"], r["ppe_iterations"], r["amg_setups"], r["bytes_per_particle"]))
    exponents = []
    for solver in ("diagonal", "BoomerAMG"):
        s = [r for r in rows if r["case"] == "scaling" and r["solver"] == solver and r["particles"] >= 15000]
        if len(s) >= 2:
            ns = [r["particles"] for r in s]
            exponents.append((solver, fit_exponent(ns, [r["ms_per_step"] for r in s]),
                              fit_exponent(ns, [r["ms_PPE_solve"] for r in s]), min(ns), max(ns)))
    if exponents:
        md += ["", "Fitted exponents of time per step against N (scaling case, N >= 15k):", "",
               "| p solver | total | PPE solve | N range |", "|---|---|---|---|"]
        md += ["| %s | %.2f | %.2f | %d - %d |" % e for e in exponents]
    open(os.path.join(out, "benchmark.md"), "w").write("\n".join(md) + "\n")
    print("\n".join(md))
    plot(rows, exponents, os.path.join(out, "scaling.png"))


def plot(rows, exponents, path):
    if not use_python_with("matplotlib", required=False):
        print("benchmark.py: no matplotlib: no plot")
        return
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    if not any(r["case"] == "scaling" for r in rows):
        return
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    slopes = {e[0]: e for e in exponents}
    for solver, colour in (("diagonal", "tab:blue"), ("BoomerAMG", "tab:red")):
        s = [r for r in rows if r["case"] == "scaling" and r["solver"] == solver]
        if not s:
            continue
        ns = [r["particles"] for r in s]
        e = slopes.get(solver)
        tag = lambda i: " (N^%.2f)" % e[i] if e else ""  # noqa: E731
        ax.loglog(ns, [r["ms_per_step"] for r in s], "o-", color=colour, label="PCG %s: step%s" % (solver, tag(1)))
        ax.loglog(ns, [r["ms_PPE_solve"] for r in s], "s--", color=colour, label="PCG %s: PPE solve%s" % (solver, tag(2)))
    ax.set_xlabel("particles N")
    ax.set_ylabel("wall time per step (ms)")
    threads = sorted({r["threads"] for r in rows if r["case"] == "scaling"})
    ax.set_title("mpsBenchmark scaling: dam break, %s thread(s)" % "/".join(str(t) for t in threads))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print("wrote", path)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--header", action="store_true")
    ap.add_argument("--line")
    ap.add_argument("--summary")
    ap.add_argument("--out", default="results")
    a = ap.parse_args()
    if a.header:
        print(HEADER)
    if a.line:
        print(line(parse(a.line)))
    if a.summary:
        summary(a.summary, a.out)


if __name__ == "__main__":
    main()
