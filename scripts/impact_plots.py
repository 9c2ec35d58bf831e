#!/usr/bin/python3
"""The plots of an impact run (docs/IMPACT.md) from a `demcrete run` folder: projectile (its
velocity along the shot line and the spheres' force on it against time, the residual
velocity and its window), energy (where the projectile's kinetic energy went: the terms of
the energy balance against time) and section (the slab's cross-section through the shot
line: the links broken within a largest diameter of it, by depth from the struck face,
coloured by the time they broke; the crater, the tunnel and the scabbing cone). plot_run.py
calls draw_projectile, draw_energy and draw_section where summary.json has "impact".
Usage: /usr/bin/python3 scripts/impact_plots.py DIR  (writes DIR/plots/)"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ENERGY = [("E_kinetic", "kinetic"), ("E_elastic", "elastic"), ("D_friction", "friction"),
          ("D_compaction", "compaction"), ("D_softening", "softening and breakage"),
          ("D_rolling", "rolling"), ("D_damping", "damping")]


def shot_frame(summary):
    """the struck face's axis, its side (+1: hi), the shot direction and point, the box"""
    i = summary["impact"]
    axis, side = "xyz".index(i["face"][0]), 1 if i["face"].endswith("hi") else -1
    box = np.array(i["target_box"]["lo"]), np.array(i["target_box"]["hi"])
    return axis, side, np.array(i["direction"]), np.array(i["impact_point"]), box


def draw_projectile(ax, c, s):
    i = s["impact"]
    d = np.array(i["direction"])
    t = np.array(c["time"]) * 1e3
    v = sum(d[k] * np.array(c["projectile_v" + "xyz"[k]]) for k in range(3))
    f = -sum(d[k] * np.array(c["projectile_f" + "xyz"[k]]) for k in range(3))  # resisting > 0
    ax.plot(t, v, "tab:blue", label="velocity along the shot line")
    ax.axhline(i["residual_velocity"], color="tab:blue", ls=":",
               label=f"residual {i['residual_velocity']:.0f} m/s ({i['stopped_by']})")
    ax.set(xlabel="time [ms]", ylabel="projectile velocity [m/s]",
           title=f"projectile at {i['striking_velocity']:.0f} m/s")
    ax.legend(fontsize=7, loc="lower left")
    twin = ax.twinx()
    twin.plot(t, f / 1e3, "tab:red", lw=0.8)
    twin.set_ylabel("resisting force [kN]", color="tab:red")


def draw_energy(ax, c, s):
    t = np.array(c["time"]) * 1e3
    for key, label in ENERGY:
        if key in c and max(abs(x) for x in c[key]) > 0:
            ax.plot(t, np.array(c[key]), label=label)
    e = s.get("energy", {})
    ax.set(xlabel="time [ms]", ylabel="energy [J]",
           title=f"energy balance (error {e.get('relative_error_highest', 0):.1e} at worst)")
    ax.legend(fontsize=7)


def draw_section(ax, folder, s):
    axis, side, d, point, (lo, hi) = shot_frame(s)
    path = os.path.join(folder, "broken_links.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    across = [k for k in range(3) if k != axis]
    # the section's plane holds the shot line and the first axis across it
    horizontal, normal = across[0], across[1]
    x = np.array([[float(r[a]) for a in "xyz"] for r in rows]).reshape(-1, 3)
    step = np.array([float(r["step"]) for r in rows])
    rmax = s.get("impact", {}).get("largest_radius", 0.0) or 0.05 * (hi[axis] - lo[axis])
    near = np.abs(x[:, normal] - point[normal]) <= 2 * rmax
    face = hi[axis] if side > 0 else lo[axis]
    depth = side * (face - x[near, axis]) * 1e3
    sc = ax.scatter((x[near, horizontal] - point[horizontal]) * 1e3, depth, c=step[near], s=3,
                    cmap="viridis")
    thickness = (hi[axis] - lo[axis]) * 1e3
    width = (lo[horizontal] - point[horizontal]) * 1e3, (hi[horizontal] - point[horizontal]) * 1e3
    ax.plot([width[0], width[1], width[1], width[0], width[0]], [0, 0, thickness, thickness, 0],
            "k", lw=0.8)
    # the shot line
    slope = d[horizontal] / abs(d[axis]) if d[axis] != 0 else 0.0
    ax.plot([0, slope * thickness], [0, thickness], "r--", lw=0.8, label="shot line")
    ax.set(xlabel=f"{'xyz'[horizontal]} from the impact point [mm]",
           ylabel="depth from the struck face [mm]", aspect="equal",
           title=f"broken links within {2 * rmax * 1e3:.1f} mm of the section")
    ax.invert_yaxis()
    ax.legend(fontsize=7)
    plt.colorbar(sc, ax=ax, label="step it broke in", shrink=0.8)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    import plot_run
    folder = sys.argv[1]
    c, s = plot_run.load(folder)
    plot_run.plot_impact(folder, c, s)


if __name__ == "__main__":
    main()
