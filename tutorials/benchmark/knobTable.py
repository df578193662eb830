#!/usr/bin/env python3
"""The knob study's table (run by knobStudy): one row per setting, DSME and hydrostatic side by side.

    knobTable.py RESULTS CASES   reads RESULTS/dsme/summary.csv, RESULTS/hydrostatic/hydrostaticSeries.csv
                                 and the DSME logs in CASES/<setting>, writes RESULTS/knobs.csv and prints
                                 the Markdown table
"""
import csv
import os
import sys


def read(path, key):
    try:
        with open(path, newline="") as f:
            return {r[key]: r for r in csv.DictReader(f)}
    except OSError:
        return {}


def num(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return float("nan")


def courant_share(case):
    """Share of the steps whose deltaT was below the run's largest, i.e. set by maxCo (nan without a log)."""
    try:
        dts = [float(line.split()[2]) for line in open(os.path.join(case, "log.mpsSloshingFoam"), errors="replace")
               if line.startswith("deltaT = ")]
    except (OSError, ValueError, IndexError):
        return float("nan")
    if not dts:
        return float("nan")
    cap = max(dts)
    return sum(dt < 0.999 * cap for dt in dts) / len(dts)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    res, cases = sys.argv[1], sys.argv[2]
    dsme = read(os.path.join(res, "dsme", "summary.csv"), "method")
    hydro = read(os.path.join(res, "hydrostatic", "hydrostaticSeries.csv"), "case")
    order = ["tol-1e-4", "tol-1e-6", "default", "tol-1e-10", "maxCo-0.1", "maxCo-0.2", "maxCo-0.3", "maxCo-0.4"]
    rows = []
    for k in order:
        # The maxCo rows (maxDeltaT lifted) are compared with maxCo-0.2, the others with the default.
        base = dsme.get("maxCo-0.2" if k.startswith("maxCo") else "default", {})
        d, h = dsme.get(k, {}), hydro.get(k, {})
        peak, base_peak = num(d.get("P3meanPeak_Pa")), num(base.get("P3meanPeak_Pa"))
        wall, base_wall = num(d.get("wallTime_s")), num(base.get("wallTime_s"))
        rows.append({
            "setting": k, "dsme_status": d.get("status", "missing"), "dsme_endTime_s": d.get("endTime_s", ""),
            "dsme_steps": d.get("steps", ""), "courant_limited_share": courant_share(os.path.join(cases, k)), "dsme_wall_s": wall, "dsme_wall_vs_default": wall / base_wall,
            "ppe_iterations": num(d.get("meanPpeIterations")), "P3_mean_peak_Pa": peak,
            "P3_mean_peak_vs_default": peak / base_peak - 1, "P3_max_peak_Pa": num(d.get("P3maxPeak_Pa")),
            "oscillation_index": num(d.get("oscillationIndex")),
            "misdetected_per_step": num(d.get("meanMisdetectedInterior")),
            "hydrostatic_p_rms_error": num(h.get("p_rms_error_end")), "hydrostatic_drift_m": num(h.get("drift_m")),
        })
    with open(os.path.join(res, "knobs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    print("| setting | DSME run | steps | steps at the Courant limit | wall time (s) | vs reference | PPE iterations/step | P3 mean impact peak (Pa) "
          "| vs reference | P3 max peak (Pa) | oscillation index | misdetected/step | hydrostatic p RMS error | "
          "still-level drift (mm) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(("| %s | %s | %s | %.0f %% | %.0f | %.2f | %.1f | %.0f | %+.1f %% | %.0f | %.3f | %.2f | %.2f %% | %+.2f |" % (
            r["setting"], r["dsme_status"] if r["dsme_status"] != "completed" else "reached " + r["dsme_endTime_s"],
            r["dsme_steps"], 100 * r["courant_limited_share"], r["dsme_wall_s"], r["dsme_wall_vs_default"], r["ppe_iterations"], r["P3_mean_peak_Pa"],
            100 * r["P3_mean_peak_vs_default"], r["P3_max_peak_Pa"], r["oscillation_index"],
            r["misdetected_per_step"], 100 * r["hydrostatic_p_rms_error"], 1000 * r["hydrostatic_drift_m"])
        ).replace("nan %", "-").replace("| nan", "| -").replace("| +nan", "| -"))
    print()
    print("Reference: the default (tolerance 1e-8, maxCo 0.2, maxDeltaT 5e-4) for the tolerance rows; maxCo-0.2 "
          "(maxDeltaT raised to 0.1 l0 s/m) for the maxCo rows. The hydrostatic tank is still, so its step is set by "
          "maxDeltaT alone: it has no maxCo rows (nan).")


if __name__ == "__main__":
    main()
