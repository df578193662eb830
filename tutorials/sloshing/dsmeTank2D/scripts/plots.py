"""Figures of the DSME method comparison (matplotlib, called by postProcess.py).

P3_<method>.png     P3 against time, raw and low-pass, impact peaks marked
                    (the paper's figs 3, 5, 7)
P3_comparison.png   the three methods on one figure
particles_t<t>.png  particles at t (nearest written time) coloured by the
                    free-surface flag and by pressure, MPS-MST and MPS-MST-MFS
                    (the paper's fig 6)
misdetection.png    interior fluid particles flagged as surface, per step
"""

import math
import os
import re

import matplotlib.pyplot as plt

import mpsPost

COLOURS = {"traditional": "tab:red", "MPS-MST": "tab:orange", "MPS-MST-MFS": "tab:blue"}
DEPTH, SECTORS = 3.0, 8   # the surfaceMisdetection settings of system/controlDict


def colour(name):
    return COLOURS.get(name, "k")


def p3_figure(name, r, out):
    t, cols = r["times"], r["cols"]
    if not cols:
        return None
    fig, ax = plt.subplots(figsize=(10, 3.6))
    ax.plot(t, [p / 1000 for p in cols[mpsPost.P3]], lw=0.4, color=colour(name), alpha=0.6, label="P3")
    m = r["p3"]
    if "uniform" in m:
        ut, _, lp = m["uniform"]
        ax.plot(ut, [p / 1000 for p in lp], lw=1.6, color="k", label="low-pass ({:.1f} Hz)".format(m["fc"]))
    ax.plot(m["peakTimes"], [p / 1000 for p in m["peaks"]], "v", color="k", ms=5, label="impact peak per period")
    idx = "-" if m["index"] is None else "{:.3f}".format(m["index"])
    ax.set_title("{}: P3 (left wall, still-water level); oscillation index {}".format(name, idx))
    ax.set_xlabel("t (s)")
    ax.set_ylabel("p (kPa)")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    path = os.path.join(out, "P3_{}.png".format(name))
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def comparison_figure(results, out):
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(10, 6.5), sharex=True)
    for name, r in results.items():
        if not r["cols"]:
            continue
        top.plot(r["times"], [p / 1000 for p in r["cols"][mpsPost.P3]], lw=0.5, color=colour(name), alpha=0.7,
                 label=name)
        if "uniform" in r["p3"]:
            ut, _, lp = r["p3"]["uniform"]
            bottom.plot(ut, [p / 1000 for p in lp], lw=1.4, color=colour(name), label=name)
    top.set_title("P3 pressure, raw")
    bottom.set_title("P3 pressure, low-pass")
    for ax in (top, bottom):
        ax.set_ylabel("p (kPa)")
        ax.grid(alpha=0.3)
        ax.legend(loc="upper left", fontsize=8)
    bottom.set_xlabel("t (s)")
    fig.tight_layout()
    path = os.path.join(out, "P3_comparison.png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def read_l0(case):
    with open(os.path.join(case, "constant", "particleProperties")) as f:
        return float(re.search(r"^l0\s+(\S+);", f.read(), re.M).group(1))


def interior_flags(x, y, flagged, l0):
    """The surfaceMisdetection test: a particle at [DEPTH, DEPTH+1) l0 in every sector."""
    rin, rout = DEPTH * l0, (DEPTH + 1) * l0
    cell = rout
    grid = {}
    for j, (a, b) in enumerate(zip(x, y)):
        grid.setdefault((int(math.floor(a / cell)), int(math.floor(b / cell))), []).append(j)
    out = []
    for i in flagged:
        ci, cj = int(math.floor(x[i] / cell)), int(math.floor(y[i] / cell))
        seen = set()
        for di in (-1, 0, 1):
            for dj in (-1, 0, 1):
                for j in grid.get((ci + di, cj + dj), ()):
                    dx, dy = x[j] - x[i], y[j] - y[i]
                    r = math.hypot(dx, dy)
                    if rin <= r < rout:
                        seen.add(min(int((math.atan2(dy, dx) + math.pi) * SECTORS / (2 * math.pi)), SECTORS - 1))
        if len(seen) == SECTORS:
            out.append(i)
    return out


def marker_area(fig, ax, l0, width):
    """Scatter marker area (pt²) of a disc about 0.9 l0 across at the axes' scale."""
    points_per_m = ax.get_position().width * fig.get_figwidth() * 72 / (1.05 * width)
    return max(0.2, (0.9 * l0 * points_per_m) ** 2)


def particles_figure(results, out, t_want):
    names = [n for n in ("MPS-MST", "MPS-MST-MFS") if n in results]
    if not names:
        return None
    fig, axes = plt.subplots(len(names), 2, figsize=(13, 3.9 * len(names)), squeeze=False)
    shown = []
    for row, name in zip(axes, names):
        found = mpsPost.nearest_time(name, t_want)
        if not found:
            for ax in row:
                ax.set_axis_off()
            continue
        t, folder = found
        shown.append(t)
        pos = mpsPost.read_field(os.path.join(folder, "positions"))
        typ = mpsPost.read_field(os.path.join(folder, "particleType"))
        fs = mpsPost.read_field(os.path.join(folder, "freeSurface"))
        p = mpsPost.read_field(os.path.join(folder, "p"))
        x, y = [q[0] for q in pos], [q[1] for q in pos]
        fluid = [i for i, k in enumerate(typ) if k == 0]
        wall = [i for i, k in enumerate(typ) if k == 1]
        dummy = [i for i, k in enumerate(typ) if k == 2]
        flagged = [i for i in fluid if fs[i]]
        l0 = read_l0(name)
        inner = interior_flags(x, y, flagged, l0)
        s = marker_area(fig, row[0], l0, max(x) - min(x))
        ax = row[0]
        ax.scatter([x[i] for i in dummy], [y[i] for i in dummy], s=s, c="0.85", lw=0)
        ax.scatter([x[i] for i in wall], [y[i] for i in wall], s=s, c="0.5", lw=0)
        ax.scatter([x[i] for i in fluid if not fs[i]], [y[i] for i in fluid if not fs[i]], s=s, c="#9ecae1", lw=0,
                   label="interior")
        ax.scatter([x[i] for i in flagged], [y[i] for i in flagged], s=s, c="tab:red", lw=0,
                   label="flagged surface ({})".format(len(flagged)))
        ax.scatter([x[i] for i in inner], [y[i] for i in inner], s=s * 9, facecolors="none", edgecolors="k", lw=1.0,
                   label="flagged but interior ({})".format(len(inner)))
        ax.set_title("{}: free-surface flag, t = {:g} s".format(name, t))
        ax.legend(loc="upper right", fontsize=7)
        ax = row[1]
        wet = fluid + wall
        pk = [p[i] / 1000 for i in wet]
        srt = sorted(pk)
        vmax = srt[int(0.995 * (len(srt) - 1))] if srt else 1
        sc = ax.scatter([x[i] for i in wet], [y[i] for i in wet], s=s, c=pk, cmap="jet", vmin=0, vmax=max(vmax, 0.1),
                        lw=0)
        fig.colorbar(sc, ax=ax, label="p (kPa)", shrink=0.85)
        ax.set_title("{}: pressure, t = {:g} s".format(name, t))
        for a in row:
            a.set_aspect("equal")
            a.set_xlabel("x (m)")
            a.set_ylabel("y (m)")
    fig.tight_layout()
    label = "{:g}".format(shown[0]) if shown else "{:g}".format(t_want)
    path = os.path.join(out, "particles_t{}.png".format(label))
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path


def misdetection_figure(results, out):
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    for name, r in results.items():
        t, flagged, interior = r["mis"]
        if not t:
            continue
        mi = sum(interior) / len(interior)
        top.plot(t, interior, lw=0.6, color=colour(name), label="{} (mean {:.2f})".format(name, mi))
        bottom.plot(t, flagged, lw=0.6, color=colour(name), label="{} (mean {:.0f})".format(name, sum(flagged) / len(t)))
    top.set_title("Fluid particles flagged as free surface that are interior ({:g} l0 all round, {} sectors)".format(
        DEPTH, SECTORS))
    bottom.set_title("All fluid particles flagged as free surface")
    for ax in (top, bottom):
        ax.set_ylabel("particles")
        ax.grid(alpha=0.3)
        ax.legend(loc="upper left", fontsize=8)
    bottom.set_xlabel("t (s)")
    fig.tight_layout()
    path = os.path.join(out, "misdetection.png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def make_all(results, out, t_want):
    files = [p3_figure(n, r, out) for n, r in results.items()]
    files += [comparison_figure(results, out), particles_figure(results, out, t_want), misdetection_figure(results, out)]
    return [f for f in files if f]
