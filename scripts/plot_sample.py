#!/usr/bin/python3
"""Plot a sample report of `demcrete pack` (its JSON on stdout): the radius histogram, the
link orientation histogram (the paper's figs. 9 and 10) and, where the report has one, the
compacity profile by depth from the wall against the bulk and its +-5 % band, as PNG and SVG.
Usage: /usr/bin/python3 scripts/plot_sample.py REPORT.json [OUT.png]"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def bars(ax, histogram, scale, xlabel):
    edges = [e * scale for e in histogram["edges"]]
    counts = histogram["counts"]
    widths = [b - a for a, b in zip(edges, edges[1:])]
    ax.bar(edges[:-1], counts, width=widths, align="edge", edgecolor="black", linewidth=0.4)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("count")
    ax.grid(alpha=0.3)


WALL_BAND = 0.05  # the layers near the wall should lie within 5 % of the bulk


def profile(ax, p, mean_diameter):
    edges = [e / mean_diameter for e in p["edges"]]
    widths = [b - a for a, b in zip(edges, edges[1:])]
    ax.bar(edges[:-1], p["fraction"], width=widths, align="edge", edgecolor="black", linewidth=0.4)
    if p["bulk"] > 0:
        ax.axhline(p["bulk"], color="black", linewidth=0.8, label="bulk")
        ax.axhspan(p["bulk"] * (1 - WALL_BAND), p["bulk"] * (1 + WALL_BAND), color="grey",
                   alpha=0.3, label="bulk +- 5 %")
        ax.axvline(p["bulk_depth"] / mean_diameter, color="grey", linestyle="--", linewidth=0.8)
        ax.legend(loc="lower right")
    ax.set_xlabel("depth from the nearest wall [mean diameters]")
    ax.set_ylabel("solid fraction")
    ax.set_ylim(0.4, 0.7)
    ax.grid(alpha=0.3)


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    source = sys.argv[1]
    target = sys.argv[2] if len(sys.argv) == 3 else source.rsplit(".", 1)[0] + ".png"
    with open(source) as f:
        report = json.load(f)
    has_profile = "compacity_profile" in report
    fig, axes = plt.subplots(1, 3 if has_profile else 2, figsize=(15 if has_profile else 10, 4))
    bars(axes[0], report["radius_histogram"], 1e3, "radius [mm]")
    orientation = report["orientation_histogram"]
    bars(axes[1], orientation, 1.0, orientation.get("quantity", "|cos| to the axial axis"))
    if has_profile:
        profile(axes[2], report["compacity_profile"], 2 * report["r_mean"])
    shape = report.get("shape", {}).get("kind", "box")
    fig.suptitle(
        f"{shape}, {report['n_particles']} spheres, compacity {report['compacity']:.3f}, "
        f"gamma {report['interaction_range']:.3f}, {report['mean_links']:.2f} links/sphere, "
        f"isotropy {report['isotropy']:.3f}"
    )
    fig.tight_layout()
    fig.savefig(target, dpi=110)
    fig.savefig(os.path.splitext(target)[0] + ".svg")  # and a vector copy beside it
    print(target)


if __name__ == "__main__":
    main()
