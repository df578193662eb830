#!/usr/bin/env python3
"""Hydrostatic tank over l0 and method: pressure error, wall-gauge noise, level drift.

usage: hydrostaticSeries.py [--out DIR] [--from T] [--plots] CASE [CASE ...]

Per case (its l0 from system/mpsBlockParticlesDict, its method from the two
model words of system/mpsSchemes):
  - pressure: at every written time t >= --from (default 1 s), the free surface
    is the mean height of the surface-flagged fluid particles plus l0/2 (a
    particle stands for a cell of size l0), h its height above the tank bottom,
    and the error of each unflagged fluid particle is (p - rho g (surface - y)) /
    (rho g h); the table gives its RMS at the last time and averaged over the
    times (the definition of tests/core/hydrostaticTests.cpp);
  - wall-gauge noise: RMS about its own mean, for t >= --from, of the
    interfaceHeight gauge 1 l0 (and 0.5 l0) from the left wall, in units of l0;
  - still-level drift: the mean of all gauges over the last 10 % of the run
    minus its value at t = 0, in mm and l0.
Writes DIR/hydrostaticSeries.md and .csv (and with --plots hydrostaticSeries.png).
"""
import argparse
import glob
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.environ.get("MPS_PROJECT_DIR") or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."), "tutorials", "scripts"))
from mpsPython import use_python_with  # noqa: E402

use_python_with("numpy")
import numpy as np  # noqa: E402

METHODS = {("numberDensity", "numberDensity"): "traditional", ("mixed", "numberDensity"): "MPS-MST",
           ("mixed", "surfaceVector"): "MPS-MST-MFS"}


def word(path, key):
    for line in open(path):
        m = re.match(r"\s*" + re.escape(key) + r"\s+([^;\s]+)\s*;", line)
        if m:
            return m.group(1)
    return None


def last_number(path, key):
    for line in open(path):
        if re.match(r"\s*" + re.escape(key) + r"\b", line):
            return [float(v) for v in re.findall(r"[-+]?\d*\.?\d+(?:[eE][-+]?\d+)?", line.split(key, 1)[1])]
    return []


def read_field(path):
    """An ascii list field (scalar or vector) as a numpy array."""
    text = open(path).read()
    body = text.split("FoamFile", 1)[-1].split("}", 1)[1]
    m = re.search(r"(\d+)\s*\(", body)
    n = int(m.group(1))
    inner = body[m.end():]
    if inner.lstrip().startswith("("):
        vals = re.findall(r"\(([^()]*)\)", inner)[:n]
        return np.array([[float(x) for x in v.split()] for v in vals])
    return np.array([float(x) for x in inner.split(")", 1)[0].split()][:n])


def times(case):
    out = []
    for d in glob.glob(os.path.join(case, "[0-9]*")):
        try:
            out.append((float(os.path.basename(d)), d))
        except ValueError:
            pass
    return sorted(out)


def pressure_errors(case, l0, rho, g, t_from):
    rms = []
    for t, d in times(case):
        if t < t_from - 1e-9 or not os.path.exists(os.path.join(d, "freeSurface")):
            continue
        x = read_field(os.path.join(d, "positions"))
        p = read_field(os.path.join(d, "p"))
        kind = read_field(os.path.join(d, "particleType"))
        surf = read_field(os.path.join(d, "freeSurface"))
        fluid = kind == 0
        y = x[:, 1]
        flagged = fluid & (surf > 0.5)
        surface = y[flagged].mean() + 0.5 * l0
        ref = rho * g * surface
        inner = fluid & ~(surf > 0.5)
        e = (p[inner] - rho * g * (surface - y[inner])) / ref
        rms.append((t, math.sqrt(float((e ** 2).mean()))))
    return rms


def stopped(case):
    """'' for a run that reached its end, else where and why it stopped (from its log)."""
    log = os.path.join(case, "log.mpsSloshingFoam")
    if not os.path.exists(log):
        return "not run"
    text = open(log, errors="replace").read()
    if re.search(r"^End\s*$", text, re.M):
        return ""
    m = re.search(r"Safety limit: (.*?)\(system", text) or re.search(r"FATAL[^\n]*\n([^\n]*)", text)
    return "stopped: " + (m.group(1).strip() if m else "see its log")


def gauges(case):
    files = sorted(glob.glob(os.path.join(case, "postProcessing", "wallGauges", "*", "height.dat")))
    if not files:
        return None, None
    xs, rows = [], []
    for line in open(files[0]):
        m = re.match(r"# Location \d+ \(([-+0-9.eE]+)", line)
        if m:
            xs.append(float(m.group(1)))
        elif line.strip() and not line.startswith("#"):
            rows.append([float(v) for v in line.split()])
    return np.array(xs), np.array(rows)


def gauge_figures(case, l0, t_from):
    xs, data = gauges(case)
    if xs is None:
        return {}
    t, H = data[:, 0], data[:, 1:]
    out = {}
    for dist, key in ((1.0, "noise1"), (0.5, "noise05")):
        k = int(np.argmin(np.abs(xs - dist * l0)))
        if abs(xs[k] - dist * l0) < 1e-6:
            h = H[t >= t_from, k]
            out[key] = float(np.sqrt(((h - h.mean()) ** 2).mean())) / l0
    level = H.mean(axis=1)
    tail = t >= t[-1] - 0.1 * (t[-1] - t[0])
    out["drift"] = float(level[tail].mean() - level[0])
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("cases", nargs="+")
    ap.add_argument("--out", default="results")
    ap.add_argument("--from", dest="t_from", type=float, default=1.0)
    ap.add_argument("--plots", action="store_true")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    rows = []
    for case in a.cases:
        l0 = float(word(os.path.join(case, "system", "mpsBlockParticlesDict"), "l0"))
        schemes = os.path.join(case, "system", "mpsSchemes")
        method = METHODS.get((word(schemes, "ppeSourceModel"), word(schemes, "freeSurfaceModel")), "other")
        rho = last_number(os.path.join(case, "constant", "transportProperties"), "rho")[-1]
        g = abs(last_number(os.path.join(case, "constant", "g"), "value")[1])
        err = pressure_errors(case, l0, rho, g, a.t_from)
        r = {"case": case, "method": method, "l0": l0, "stopped": stopped(case)}
        if err:
            r.update(t_end=err[-1][0], rms_end=err[-1][1], rms_mean=float(np.mean([e for _, e in err])))
        else:
            r.update(t_end=float("nan"), rms_end=float("nan"), rms_mean=float("nan"))
        r.update(gauge_figures(case, l0, a.t_from))
        rows.append(r)
        if r["stopped"]:
            print(f"{case}: {method}, l0 {l0:g}: {r['stopped']}")
            continue
        print(f"{case}: {method}, l0 {l0:g}: interior pressure RMS error {100 * r['rms_end']:.2f} % of rho g h at "
              f"t = {r['t_end']:g} s ({100 * r['rms_mean']:.2f} % mean over t >= {a.t_from:g} s); wall gauge 1 l0 "
              f"from the wall {r.get('noise1', float('nan')):.3f} l0 RMS (0.5 l0: {r.get('noise05', float('nan')):.3f}"
              f" l0); still-level drift {1000 * r.get('drift', float('nan')):+.2f} mm")
    md = ["| method | l0 (m) | p RMS error / (rho g h), last time | mean over t >= %g s | gauge noise 1 l0 from wall"
          " (l0 RMS) | 0.5 l0 from wall (l0 RMS) | still-level drift (mm) | (l0) |" % a.t_from,
          "|---|---|---|---|---|---|---|---|"]
    with open(os.path.join(a.out, "hydrostaticSeries.csv"), "w") as csv:
        csv.write("method,l0,p_rms_error_end,p_rms_error_mean,gauge_noise_1l0,gauge_noise_05l0,drift_m,case\n")
        for r in sorted(rows, key=lambda r: (r["method"], -r["l0"])):
            n1, n05, dr = r.get("noise1", float("nan")), r.get("noise05", float("nan")), r.get("drift", float("nan"))
            if r["stopped"]:
                md.append(f"| {r['method']} | {r['l0']:g} | {r['stopped']} | | | | | |")
                csv.write(f"{r['method']},{r['l0']:g},nan,nan,nan,nan,nan,{os.path.basename(r['case'])}\n")
                continue
            md.append(f"| {r['method']} | {r['l0']:g} | {100 * r['rms_end']:.2f} % | {100 * r['rms_mean']:.2f} % |"
                      f" {n1:.3f} | {n05:.3f} | {1000 * dr:+.2f} | {dr / r['l0']:+.3f} |")
            csv.write(f"{r['method']},{r['l0']:g},{r['rms_end']:.5f},{r['rms_mean']:.5f},{n1:.4f},{n05:.4f},{dr:.6f},"
                      f"{os.path.basename(r['case'])}\n")
    with open(os.path.join(a.out, "hydrostaticSeries.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("\n".join(md))
    if a.plots:
        plot(rows, a.out)


def plot(rows, out):
    use_python_with("matplotlib")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for m in sorted({r["method"] for r in rows}):
        rr = sorted((r for r in rows if r["method"] == m and not r["stopped"]), key=lambda r: r["l0"])
        l0 = [r["l0"] for r in rr]
        ax[0].loglog(l0, [100 * r["rms_mean"] for r in rr], "o-", label=m)
        ax[1].loglog(l0, [r.get("noise1", float("nan")) for r in rr], "o-", label=m)
    ax[0].set_ylabel("interior p RMS error (% of rho g h)")
    ax[1].set_ylabel("wall-gauge noise, 1 l0 from the wall (l0 RMS)")
    for x in ax:
        x.set_xlabel("l0 (m)")
        x.grid(alpha=0.3, which="both")
        x.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "hydrostaticSeries.png"), dpi=120)
    print("Wrote " + os.path.join(out, "hydrostaticSeries.png"))


if __name__ == "__main__":
    main()
