#!/usr/bin/python3
"""The splitting test's crack pattern from a `demcrete run` folder of a disc loaded across
its diameter: DIR/broken_links.csv (the broken links' midpoints, written by the library) is
projected onto the disc's plane (x, y), each midpoint coloured by the step it broke in, with
the disc's outline, the loaded diameter (along y, the platens above and below) and the band
of width D/10 around it that summary.json's crack_band_fraction counts. Also the platens'
load P against eps1 with its peak. plot_run.py calls draw_cracks and draw_splitting_load
where the folder has broken_links.csv.
Usage: /usr/bin/python3 scripts/crack_pattern.py DIR  (writes DIR/plots/crack_pattern.png)"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load_cracks(folder):
    with open(os.path.join(folder, "broken_links.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in ("step", "x", "y", "z")}


def disc_of(folder):
    """centre (x, y) and diameter [m] of the disc: its bounding box, where the x and y
    planes stand in curve.csv's first row"""
    with open(os.path.join(folder, "curve.csv"), newline="") as f:
        first = next(csv.DictReader(f))
    x = 0.5 * (float(first["x_lo_x"]) + float(first["x_hi_x"]))
    y = 0.5 * (float(first["y_lo_y"]) + float(first["y_hi_y"]))
    return x, y, float(first["x_hi_x"]) - float(first["x_lo_x"])


def draw_cracks(ax, folder, summary):
    links = load_cracks(folder)
    cx, cy, d = disc_of(folder)
    mm = 1e3
    t = np.linspace(0, 2 * np.pi, 200)
    ax.plot(mm * (cx + 0.5 * d * np.cos(t)), mm * (cy + 0.5 * d * np.sin(t)), "k-", lw=0.8)
    ax.plot([mm * cx, mm * cx], [mm * (cy - 0.5 * d), mm * (cy + 0.5 * d)], "r--", lw=1,
            label="loaded diameter")
    half = 0.5 * summary.get("crack_band_width", 0.1 * d)
    for side in (-1, 1):
        ax.axvline(mm * (cx + side * half), color="r", lw=0.5, alpha=0.5)
    if links["step"].size:
        sc = ax.scatter(mm * links["x"], mm * links["y"], c=links["step"], s=4, cmap="viridis")
        plt.colorbar(sc, ax=ax, label="step it broke in")
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm] (loading axis)")
    fraction = summary.get("crack_band_fraction")
    band = f", {100 * fraction:.1f} % within the band D/10" if fraction is not None else ""
    ax.set_title(f"{links['step'].size} broken links{band}", fontsize=9)
    ax.legend(loc="upper right", fontsize=7)


def draw_splitting_load(ax, columns, summary):
    load = 0.5 * (np.array(columns["y_lo_fn"]) + np.array(columns["y_hi_fn"]))
    eps1 = 100 * np.array(columns["eps1"])
    ax.plot(eps1, 1e-3 * load, "b-")
    if "splitting_load" in summary:
        ax.plot([100 * summary["splitting_eps1_at_peak"]], [1e-3 * summary["splitting_load"]],
                "ro", label=f"P = {1e-3 * summary['splitting_load']:.2f} kN, "
                f"f_ct,sp = {1e-6 * summary['splitting_strength']:.3f} MPa")
        ax.legend(fontsize=7)
    ax.set_xlabel("eps1 [%] (platen strain across the diameter)")
    ax.set_ylabel("P [kN] (the platens' mean normal force)")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    folder = sys.argv[1]
    summary = json.load(open(os.path.join(folder, "summary.json")))
    out = os.path.join(folder, "plots")
    os.makedirs(out, exist_ok=True)
    fig, ax = plt.subplots(figsize=(6, 5.5))
    draw_cracks(ax, folder, summary)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "crack_pattern.png"), dpi=110)
    print(out)


if __name__ == "__main__":
    main()
