#!/usr/bin/python3
"""Does the membrane hold the specimen? For each snapshot of a run with a membrane (M1,
docs/PROTOCOLS.md), every sphere centre near the membrane against the membrane's local
radius: the largest radius of the membrane's nodes within two node spacings of the centre,
along the axis and around it. Prints a line per snapshot and exits 1 if a centre lies
outside, 2 if the run has no membrane snapshots.

    /usr/bin/python3 scripts/membrane_containment.py RUN_FOLDER

The cylinder's axis is the loading axis y (docs/SAMPLE.md); the membrane is the body whose
snapshots hold its nodes (the platens' hold four points). A centre with no membrane node
within reach (deep inside, or beyond the membrane's ends, where the platens hold it) is not
the membrane's to hold and is not counted.
"""
import glob
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from campaign_data import read_vtp  # noqa: E402


def cylindrical(points, centre):
    """Radius, angle about the y axis through centre (x, z), and height."""
    d = points[:, [0, 2]] - centre
    return np.hypot(d[:, 0], d[:, 1]), np.arctan2(d[:, 1], d[:, 0]), points[:, 1]


def membrane_files(run, step):
    """The snapshot of the body with the most points at this step (the membrane)."""
    best, most = None, 0
    for path in glob.glob(os.path.join(run, "snapshots", f"body*_{step}.vtp")):
        n = len(read_vtp(path)["points"])
        if n > most:
            best, most = path, n
    return best if most > 100 else None


def check(spheres, nodes):
    """(spheres near the membrane, centres outside, the smallest local gap [m], spacing)."""
    centre = nodes[:, [0, 2]].mean(axis=0)
    rn, an, yn = cylindrical(nodes, centre)
    rs, as_, ys = cylindrical(spheres, centre)
    # the node spacing: the membrane's area shared among its nodes, as squares
    height = yn.max() - yn.min()
    spacing = np.sqrt(2 * np.pi * np.median(rn) * height / len(nodes))
    near, outside, closest = 0, 0, np.inf
    for i in np.nonzero(rs > rn.min() - 3 * spacing)[0]:
        around = np.abs((an - as_[i] + np.pi) % (2 * np.pi) - np.pi) * np.maximum(rn, rs[i])
        local = (np.abs(yn - ys[i]) <= 2 * spacing) & (around <= 2 * spacing)
        if not local.any():
            continue
        near += 1
        gap = rn[local].max() - rs[i]
        closest = min(closest, gap)
        outside += gap < 0
    return near, outside, closest, spacing


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    run = sys.argv[1]
    snapshots = sorted(glob.glob(os.path.join(run, "snapshots", "spheres_*.vtp")))
    checked, bad = 0, 0
    for path in snapshots:
        step = re.search(r"spheres_(\d+)\.vtp$", path).group(1)
        membrane = membrane_files(run, step)
        if membrane is None:
            continue
        near, outside, closest, spacing = check(read_vtp(path)["points"],
                                                read_vtp(membrane)["points"])
        gap = f"the closest {closest * 1e3:.2f} mm inside" if near else "none near it"
        print(f"step {int(step)}: {near} sphere centres near the membrane, {outside} outside; "
              f"{gap} (node spacing {spacing * 1e3:.2f} mm)")
        checked += 1
        bad += outside > 0
    if checked == 0:
        print(f"{run}: no membrane snapshots", file=sys.stderr)
        sys.exit(2)
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
