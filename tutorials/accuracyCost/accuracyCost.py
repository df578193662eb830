#!/usr/bin/env python3
"""The accuracy-cost map (see Allrun): reads runs/<case>/<run>/ (run.info, the
tutorial's results CSV, the solver log) and writes OUT/accuracyCost.csv,
OUT/accuracyCost.md, OUT/accuracyCost_<case>.png and OUT/accuracyCostOrder.png.

Errors, in %:
  freeDecay         |period - T1| / T1 (results/freeDecay.csv); damping ratio beside it
  hydrostatic       interior p RMS error / (rho g h), mean over t >= 1 s (results/hydrostaticSeries.csv)
  damBreakPressure  mean over sensors 1, 3, 4 of |first peak / experiment's - 1| (results/lobovsky.csv)
Cost: the solver's wall time per simulated second, one thread.
A free decay whose damped-cosine fit has R^2 below 0.9 has not resolved the
mode (a wave of a fraction of a particle, or noise): it stays in the tables,
marked, but is left out of the orders, the Pareto front and the thresholds.
"""
import argparse
import csv
import glob
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.environ.get("MPS_PROJECT_DIR") or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", ".."), "tutorials", "scripts"))
from mpsPython import use_python_with  # noqa: E402

use_python_with("numpy", "matplotlib")
import numpy as np  # noqa: E402

CASES = ["freeDecay", "hydrostatic", "damBreakPressure"]
TITLES = {"freeDecay": "free decay: period error", "hydrostatic": "hydrostatic: p RMS error / (rho g h)",
          "damBreakPressure": "dam break (Lobovsky): first-peak error"}
THRESHOLDS = [1.0, 5.0, 10.0]
BASE_TOL, BASE_CO = 1e-8, 0.2
MIN_R2 = 0.9


def read_info(run):
    info = dict(kv.split("=", 1) for kv in open(os.path.join(run, "run.info")).read().split())
    for k in ("l0", "tolerance", "maxCo", "endTime"):
        info[k] = float(info[k])
    return info


def solver_log(run):
    logs = sorted(glob.glob(os.path.join(run, "**", "log.mpsSloshingFoam"), recursive=True))
    return logs[0] if logs else None


def log_figures(path):
    """status, wall time, steps, particles, simulated time, reason (for a stop)."""
    out = {"status": "not run", "wall": math.nan, "steps": 0, "particles": 0, "simulated": math.nan, "reason": "",
           "solve": math.nan, "iterations": math.nan}
    if path is None:
        return out
    text = open(path, errors="replace").read()
    times = re.findall(r"^Time = ([0-9.eE+-]+)", text, re.M)
    walls = re.findall(r"(?:ExecutionTime|WallTime) = ([0-9.eE+-]+)", text)
    m = re.search(r"^Steps (\d+), mean PPE iterations ([0-9.eE+-]+)", text, re.M)
    solve = re.search(r"^\s*PPE solve\s+([0-9.]+)", text, re.M)
    n = re.search(r"Particles: (\d+) fluid, (\d+) wall", text)
    out["simulated"] = float(times[-1]) if times else math.nan
    out["wall"] = float(walls[-1]) if walls else math.nan
    out["steps"] = int(m.group(1)) if m else len(times)
    out["iterations"] = float(m.group(2)) if m else math.nan
    out["solve"] = float(solve.group(1)) if solve else math.nan
    out["particles"] = int(n.group(1)) + int(n.group(2)) if n else 0
    if re.search(r"^End$", text, re.M):
        out["status"] = "finished"
    else:
        stop = re.search(r"^.*(?:Safety limit|FOAM FATAL|FATAL ERROR).*$", text, re.M)
        out["status"] = "stopped"
        out["reason"] = stop.group(0).strip() if stop else "no End in " + os.path.basename(path)
    return out


def rows_of(path):
    return list(csv.DictReader(open(path))) if os.path.exists(path) else []


def case_error(case, run):
    """(error %, second measure, its name, resolved); nan when the tutorial wrote no result."""
    if case == "freeDecay":
        r = rows_of(os.path.join(run, "results", "freeDecay.csv"))
        if not r:
            return math.nan, math.nan, "damping ratio", False
        return (abs(float(r[0]["period_error_percent"])), float(r[0]["damping_ratio_fit"]), "damping ratio",
                float(r[0]["r2"]) >= MIN_R2)
    if case == "hydrostatic":
        r = rows_of(os.path.join(run, "results", "hydrostaticSeries.csv"))
        if not r:
            return math.nan, math.nan, "gauge noise (l0)", False
        return 100 * float(r[0]["p_rms_error_mean"]), float(r[0]["gauge_noise_1l0"]), "gauge noise (l0)", True
    r = rows_of(os.path.join(run, "results", "lobovsky.csv"))
    if not r:
        return math.nan, math.nan, "RMS error (rho g H)", False
    peaks = [abs(float(x["peak_sim"]) / float(x["peak_exp"]) - 1) for x in r]
    rms = [float(x["rms"]) for x in r]
    return 100 * float(np.mean(peaks)), float(np.nanmean(rms)), "RMS error (rho g H)", True


def collect(root):
    runs = []
    for info_path in sorted(glob.glob(os.path.join(root, "*", "*", "run.info"))):
        run = os.path.dirname(info_path)
        r = read_info(run)
        r.update(log_figures(solver_log(run)))
        r["error"], r["second"], r["second_name"], r["resolved"] = case_error(r["case"], run)
        if r["status"] != "finished":
            r["error"] = math.nan
        r["resolved"] = r["resolved"] and np.isfinite(r["error"])
        r["cost"] = r["wall"] / r["simulated"] if r["simulated"] and r["simulated"] > 0 else math.nan
        r["sweep"] = ("tolerance" if r["tolerance"] != BASE_TOL else "maxCo" if r["maxCo"] != BASE_CO else "l0")
        r["name"] = os.path.basename(run)
        runs.append(r)
    return runs


def setting(r):
    s = f"{r['method']}, l0 {r['l0']:g}"
    if r["tolerance"] != BASE_TOL:
        s += f", tolerance {r['tolerance']:g}"
    if r["maxCo"] != BASE_CO:
        s += f", maxCo {r['maxCo']:g}"
    return s


def observed_order(rs):
    """Least-squares slope of log(error) against log(l0), and the number of points."""
    pts = [(r["l0"], r["error"]) for r in rs if r["resolved"] and r["error"] > 0]
    if len(pts) < 2:
        return math.nan, len(pts)
    x, y = np.log([p[0] for p in pts]), np.log([p[1] for p in pts])
    return float(np.polyfit(x, y, 1)[0]), len(pts)


def pareto(rs):
    """Runs no other run beats in both cost and error, cheapest first."""
    ok = sorted([r for r in rs if r["resolved"] and np.isfinite(r["cost"])], key=lambda r: (r["cost"], r["error"]))
    front, best = [], math.inf
    for r in ok:
        if r["error"] < best:
            front.append(r)
            best = r["error"]
    return front


def write_csv(runs, out):
    with open(os.path.join(out, "accuracyCost.csv"), "w") as f:
        f.write("case,method,l0,tolerance,maxCo,sweep,status,particles,steps,wallTime_s,simulatedTime_s,"
                "wallPerSimulatedSecond_s,ppeSolve_s,meanPPEIterations,error_percent,second_measure,second_measure_name,resolved,"
                "pareto\n")
        for r in runs:
            f.write(f"{r['case']},{r['method']},{r['l0']:g},{r['tolerance']:g},{r['maxCo']:g},{r['sweep']},"
                    f"{r['status']},{r['particles']},{r['steps']},{r['wall']:.2f},{r['simulated']:.4g},{r['cost']:.2f},"
                    f"{r['solve']:.2f},{r['iterations']:.1f},"
                    f"{r['error']:.4g},{r['second']:.4g},{r['second_name']},{int(r['resolved'])},{int(r.get('pareto', False))}\n")


def fmt(v, spec):
    return format(v, spec) if np.isfinite(v) else "-"


def write_md(runs, out):
    md = ["# Accuracy-cost map", "",
          "Cost: the solver's wall time per simulated second on one thread. Error: see the Allrun's header.", ""]
    for case in CASES:
        rs = [r for r in runs if r["case"] == case]
        if not rs:
            continue
        second = rs[0]["second_name"]
        md += [f"## {case}", "", f"| method | l0 (m) | tolerance | maxCo | particles | steps | wall time (s) |"
               f" wall s per simulated s | error (%) | {second} | Pareto |", "|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in sorted(rs, key=lambda r: (r["sweep"] != "l0", r["method"], -r["l0"], r["tolerance"], r["maxCo"])):
            err = fmt(r["error"], ".3g") if r["status"] == "finished" else f"{r['status']} at t = {r['simulated']:.3g} s"
            if r["status"] == "finished" and not np.isfinite(r["error"]):
                err = "no result (see the run's log.Allrun)"
            elif r["status"] == "finished" and not r["resolved"]:
                err += f" (fit R² < {MIN_R2:g}: not resolved)"
            md.append(f"| {r['method']} | {r['l0']:g} | {r['tolerance']:g} | {r['maxCo']:g} | {r['particles']} |"
                      f" {r['steps']} | {fmt(r['wall'], '.3g')} | {fmt(r['cost'], '.1f')} | {err} |"
                      f" {fmt(r['second'], '.3g')} | {'yes' if r.get('pareto') else ''} |")
        md += ["", "Observed order of the error in l0 (least squares over the finished spacings):", "",
               "| method | order | spacings |", "|---|---|---|"]
        for m in sorted({r["method"] for r in rs if r["sweep"] == "l0"}):
            p, n = observed_order([r for r in rs if r["method"] == m and r["sweep"] == "l0"])
            md.append(f"| {m} | {fmt(p, '.2f')} | {n} |")
        md += ["", "The cheapest run within each accuracy:", "", "| error within | cheapest run | error (%) |"
               " wall s per simulated s |", "|---|---|---|---|"]
        for t in THRESHOLDS:
            ok = [r for r in rs if r["resolved"] and r["error"] <= t and np.isfinite(r["cost"])]
            if ok:
                r = min(ok, key=lambda r: r["cost"])
                md.append(f"| {t:g} % | {setting(r)} | {r['error']:.3g} | {r['cost']:.1f} |")
            else:
                fin = [r for r in rs if r["resolved"]]
                best = min(fin, key=lambda r: r["error"]) if fin else None
                md.append(f"| {t:g} % | not reached" + (f" (best: {setting(best)})" if best else "") + " | " +
                          (f"{best['error']:.3g} | {best['cost']:.1f} |" if best else "- | - |"))
        md.append("")
    text = "\n".join(md) + "\n"
    open(os.path.join(out, "accuracyCost.md"), "w").write(text)
    print(text)


MARKERS = {"l0": "o", "tolerance": "^", "maxCo": "s"}


def plot(runs, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    methods = sorted({r["method"] for r in runs})
    colour = {m: f"C{i}" for i, m in enumerate(methods)}
    for case in CASES:
        rs = [r for r in runs if r["case"] == case and np.isfinite(r["error"]) and r["error"] > 0]
        if not rs:
            continue
        fig, ax = plt.subplots(figsize=(7, 5))
        loose = [r for r in rs if not r["resolved"]]
        if loose:
            ax.plot([r["cost"] for r in loose], [r["error"] for r in loose], "x", color="grey", ms=10,
                    label=f"fit R² < {MIN_R2:g} (not resolved)")
        for m in methods:
            line = sorted([r for r in rs if r["method"] == m and r["sweep"] == "l0"], key=lambda r: r["cost"])
            if line:
                ax.plot([r["cost"] for r in line], [r["error"] for r in line], "-o", color=colour[m], label=m + " (l0)")
                for r in line:
                    ax.annotate(f"{r['l0']:g}", (r["cost"], r["error"]), fontsize=7, xytext=(3, 3),
                                textcoords="offset points")
        for sweep in ("tolerance", "maxCo"):
            pts = [r for r in rs if r["sweep"] == sweep]
            for r in pts:
                ax.plot(r["cost"], r["error"], MARKERS[sweep], color=colour[r["method"]], mfc="none", ms=8)
                ax.annotate(f"{sweep} {r[sweep]:g}", (r["cost"], r["error"]), fontsize=7, xytext=(3, -9),
                            textcoords="offset points")
            if pts:
                ax.plot([], [], MARKERS[sweep], color="grey", mfc="none", label=f"{sweep} (l0 {pts[0]['l0']:g})")
        front = pareto(rs)
        ax.step([r["cost"] for r in front], [r["error"] for r in front], where="post", color="k", lw=2, alpha=0.35,
                label="Pareto front")
        for t in THRESHOLDS:
            ax.axhline(t, color="grey", ls=":", lw=0.8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("wall time per simulated second (s), one thread")
        ax.set_ylabel("error (%)")
        ax.set_title(TITLES[case])
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"accuracyCost_{case}.png"), dpi=110)
        plt.close(fig)
    fig, axes = plt.subplots(1, len(CASES), figsize=(13, 4))
    for ax, case in zip(axes, CASES):
        for m in methods:
            line = sorted([r for r in runs if r["case"] == case and r["method"] == m and r["sweep"] == "l0"
                           and r["resolved"] and r["error"] > 0], key=lambda r: r["l0"])
            if line:
                p, _ = observed_order(line)
                ax.plot([r["l0"] for r in line], [r["error"] for r in line], "-o", color=colour[m],
                        label=f"{m} (order {fmt(p, '.2f')})")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("l0 (m)")
        ax.set_ylabel("error (%)")
        ax.set_title(TITLES[case], fontsize=9)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "accuracyCostOrder.png"), dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("root", help="the runs/ folder of the Allrun")
    ap.add_argument("--out", default="results")
    a = ap.parse_args()
    runs = collect(a.root)
    if not runs:
        sys.exit(f"accuracyCost.py: no runs in {a.root}: run ./Allrun first")
    for case in CASES:
        for r in pareto([r for r in runs if r["case"] == case]):
            r["pareto"] = True
    os.makedirs(a.out, exist_ok=True)
    write_csv(runs, a.out)
    write_md(runs, a.out)
    plot(runs, a.out)
    print(f"Wrote {a.out}/accuracyCost.csv, .md, accuracyCost_<case>.png and accuracyCostOrder.png")
    not_finished = [r for r in runs if r["status"] != "finished"]
    for r in not_finished:
        print(f"accuracyCost.py: {r['case']} {r['name']}: {r['status']}"
              f"{' at t = %.4g s: %s' % (r['simulated'], r['reason']) if r['status'] == 'stopped' else ''}")


if __name__ == "__main__":
    main()
