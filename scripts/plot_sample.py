#!/usr/bin/python3
"""Plot a sample report of `demcrete pack` (its JSON on stdout): the radius histogram and
the link orientation histogram (the paper's figs. 9 and 10), as PNG and SVG.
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


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    source = sys.argv[1]
    target = sys.argv[2] if len(sys.argv) == 3 else source.rsplit(".", 1)[0] + ".png"
    with open(source) as f:
        report = json.load(f)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    bars(axes[0], report["radius_histogram"], 1e3, "radius [mm]")
    orientation = report["orientation_histogram"]
    bars(axes[1], orientation, 1.0, orientation.get("quantity", "|cos| to the axial axis"))
    fig.suptitle(
        f"{report['n_particles']} spheres, compacity {report['compacity']:.3f}, "
        f"gamma {report['interaction_range']:.3f}, {report['mean_links']:.2f} links/sphere, "
        f"isotropy {report['isotropy']:.3f}"
    )
    fig.tight_layout()
    fig.savefig(target, dpi=110)
    fig.savefig(os.path.splitext(target)[0] + ".svg")  # and a vector copy beside it
    print(target)


if __name__ == "__main__":
    main()
