#!/usr/bin/env python3
"""Table and figures of the DSME method comparison (run by ../Allrun).

    python3 scripts/postProcess.py --cases traditional MPS-MST MPS-MST-MFS \
        --time 7.6 --out results [--plots]

Writes results/summary.md, summary.csv and peaks.csv always; with --plots
(needs matplotlib) also P3_<method>.png, P3_comparison.png,
particles_t<time>.png and misdetection.png. Definitions: mpsPost.py and
docs/sloshing.md.
"""

import argparse
import csv
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpsPost  # noqa: E402

if "--plots" in sys.argv:
    mpsPost.use_python_with("matplotlib", required=False)

MODELS = {
    "traditional": ("numberDensity", "numberDensity"),
    "MPS-MST": ("mixed", "numberDensity"),
    "MPS-MST-MFS": ("mixed", "surfaceVector"),
}


def fmt(v, spec="{:.4g}"):
    return "-" if v is None else spec.format(v)


def mean(v):
    return sum(v) / len(v) if v else None


def measure(case):
    """Everything the table reports for one case."""
    log = mpsPost.read_log(case)
    times, cols = mpsPost.read_probes(case)
    p3 = mpsPost.p3_measures(times, cols[mpsPost.P3]) if cols else {"peaks": [], "lpPeaks": [], "index": None}
    mt, flagged, interior = mpsPost.misdetection(case)
    return {"log": log, "times": times, "cols": cols, "p3": p3, "mis": (mt, flagged, interior),
            "models": case_models(case)}


def case_models(case):
    """(ppeSourceModel, freeSurfaceModel) as the case's system/mpsSchemes sets them."""
    words = MODELS.get(os.path.basename(os.path.normpath(case)), ("?", "?"))
    try:
        text = re.sub(r"//[^\n]*", "", open(os.path.join(case, "system", "mpsSchemes")).read())
    except OSError:
        return words
    found = [re.search(r"^\s*" + k + r"\s+(\w+)\s*;", text, re.M) for k in ("ppeSourceModel", "freeSurfaceModel")]
    return tuple(m.group(1) if m else w for m, w in zip(found, words))


def summary_rows(results):
    rows = []
    for name, r in results.items():
        log, p3, (_, flagged, interior) = r["log"], r["p3"], r["mis"]
        src, fs = r["models"]
        frac = sum(interior) / sum(flagged) if flagged and sum(flagged) else None
        rows.append({
            "method": name, "ppeSourceModel": src, "freeSurfaceModel": fs, "status": log["status"],
            "endTime_s": log["lastTime"], "steps": log["steps"], "wallTime_s": log["wall"], "cpuTime_s": log["cpu"],
            "meanPpeIterations": log["meanIter"], "P3meanPeak_Pa": mean(p3["peaks"]),
            "P3maxPeak_Pa": max(p3["peaks"]) if p3["peaks"] else None, "P3meanLowPassPeak_Pa": mean(p3["lpPeaks"]),
            "oscillationIndex": p3["index"], "meanFlagged": mean(flagged), "meanMisdetectedInterior": mean(interior),
            "misdetectedFraction": frac, "P3peaks_Pa": " ".join("{:.0f}".format(p) for p in p3["peaks"]),
            "message": log["message"],
        })
    return rows


def write_tables(results, out):
    rows = summary_rows(results)
    with open(os.path.join(out, "summary.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if v is None else v) for k, v in r.items()})
    npk = max(len(r["p3"]["peaks"]) for r in results.values())
    with open(os.path.join(out, "peaks.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["period", "tStart_s", "tEnd_s"] + ["P3peak_Pa_" + m for m in results])
        for k in range(npk):
            w.writerow([k + 1, "{:.4f}".format(k * mpsPost.PERIOD), "{:.4f}".format((k + 1) * mpsPost.PERIOD)] +
                       ["{:.1f}".format(r["p3"]["peaks"][k]) if k < len(r["p3"]["peaks"]) else ""
                        for r in results.values()])
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write(markdown(rows, results, npk))
    return rows


def markdown(rows, results, npk):
    lines = ["# DSME sloshing: the three methods of the paper's Table 1", "",
             "| method | PPE source | free surface | status | t reached (s) | steps | wall time (s) | "
             "mean PPE iterations | P3 mean peak (Pa) | P3 max peak (Pa) | P3 low-pass peak (Pa) | "
             "oscillation index | flagged / step | misdetected interior / step | misdetected fraction |",
             "|" + " --- |" * 15]
    for r in rows:
        lines.append("| " + " | ".join([
            r["method"], r["ppeSourceModel"], r["freeSurfaceModel"], r["status"], fmt(r["endTime_s"]),
            fmt(r["steps"], "{}"), fmt(r["wallTime_s"], "{:.0f}"), fmt(r["meanPpeIterations"], "{:.1f}"),
            fmt(r["P3meanPeak_Pa"], "{:.0f}"), fmt(r["P3maxPeak_Pa"], "{:.0f}"), fmt(r["P3meanLowPassPeak_Pa"], "{:.0f}"),
            fmt(r["oscillationIndex"], "{:.3f}"), fmt(r["meanFlagged"], "{:.1f}"),
            fmt(r["meanMisdetectedInterior"], "{:.2f}"), fmt(r["misdetectedFraction"], "{:.4f}")]) + " |")
    lines += ["", "P3 peak pressure (Pa) of each complete forcing period (T = {:.4f} s):".format(mpsPost.PERIOD), "",
              "| period | " + " | ".join(results) + " |", "|" + " --- |" * (len(results) + 1)]
    for k in range(npk):
        lines.append("| {} | ".format(k + 1) + " | ".join(
            "{:.0f}".format(r["p3"]["peaks"][k]) if k < len(r["p3"]["peaks"]) else "-" for r in results.values()) + " |")
    stopped = [r for r in rows if r["status"] != "completed"]
    if stopped:
        lines += [""] + ["{} {}: {}".format(r["method"], r["status"], r["message"]) for r in stopped]
    lines += ["", "Oscillation index: RMS of P3 minus its low-pass (cut-off {:.2f} Hz, {:g} x the forcing "
              "frequency) outside the impacts, over the mean low-pass impact peak; see docs/sloshing.md.".format(
                  5.0 * mpsPost.OMEGA / (2 * 3.141592653589793), mpsPost.CUTOFF_FACTOR), ""]
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cases", nargs="+", required=True)
    ap.add_argument("--time", type=float, default=7.6, help="time of the particle figure (nearest written)")
    ap.add_argument("--out", default="results")
    ap.add_argument("--plots", action="store_true", help="make the figures (needs matplotlib)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    results = {c.rstrip("/"): measure(c) for c in a.cases}
    write_tables(results, a.out)
    print("Wrote {0}/summary.md, {0}/summary.csv, {0}/peaks.csv".format(a.out))
    print(open(os.path.join(a.out, "summary.md")).read())
    if not a.plots:
        return 0
    try:
        import matplotlib
    except ImportError:
        print("postProcess: matplotlib not available in {}: no figures".format(sys.executable))
        return 0
    matplotlib.use("Agg")
    import plots
    for f in plots.make_all(results, a.out, a.time):
        print("Wrote " + f)
    return 0


if __name__ == "__main__":
    sys.exit(main())
