#!/usr/bin/python3
"""Plot the CSV of `demcrete law`: Fn versus D - D_eq (the paper's fig. 5), Fs versus the
shear displacement, M versus the roll angle, coloured by interaction state.
Usage: /usr/bin/python3 scripts/plot_law.py FILE.csv [OUT.png]"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = {
    "tension": "tab:blue",
    "softening": "tab:purple",
    "compression-linear": "tab:green",
    "compression-hardening": "tab:red",
    "contact": "tab:orange",
    "broken": "tab:gray",
    "none": "lightgray",
}


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    source = sys.argv[1]
    target = sys.argv[2] if len(sys.argv) == 3 else source.rsplit(".", 1)[0] + ".png"
    with open(source, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{source}: no rows")
    d0 = float(rows[0]["D"])
    opening = lambda r: (float(r["D"]) - d0) * 1e6  # noqa: E731
    panels = [(opening, "Fn", "D - D(0) [um]", "Fn [N] (compression > 0)", None)]
    fn_min = min(float(r["Fn"]) for r in rows)
    if fn_min < 0:  # a zoom on the tensile part, which the compaction branch dwarfs
        panels.append((opening, "Fn", "D - D(0) [um]", "Fn [N], tensile part", (1.3 * fn_min, -2 * fn_min)))
    if any(float(r["Fs"]) != 0 for r in rows):
        panels.append((lambda r: float(r["us"]) * 1e6, "Fs_t", "shear displacement [um]", "Fs . t [N]", None))
    if any(float(r["M"]) != 0 for r in rows):
        panels.append((lambda r: float(r["theta"]) * 1e3, "M_b", "roll angle [mrad]", "M . b [N m]", None))
    fig, axes = plt.subplots(1, len(panels), figsize=(5 * len(panels), 4.5), squeeze=False)
    axes = axes[0]
    for ax, (x, column, xlabel, ylabel, ylim) in zip(axes, panels):
        if ylim:
            ax.set_ylim(*ylim)
        for state, colour in COLOURS.items():
            pts = [(x(r), float(r[column])) for r in rows if r["state"] == state]
            if pts:
                ax.plot(*zip(*pts), ".", ms=2.5, color=colour, label=state)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    axes[0].legend(markerscale=4, fontsize=8)
    fig.suptitle(source)
    fig.tight_layout()
    fig.savefig(target, dpi=110)
    print(target)


if __name__ == "__main__":
    main()
