#!/usr/bin/python3
"""Does the geometry matter? The side-by-side of a campaign that runs the same tests on
several specimens, its tests named SPECIMEN_TEST (examples/cylinder/campaign.toml: prism,
m0 and m1, each with hydrostatic_650 and triaxial_50 ... triaxial_650). From each test's
summary.json, curve.csv and last snapshot it writes, into the campaign's folder:
- geometry.md: per confinement and specimen, the peak q and eps1 at it (or the largest q
  and "no peak" where the test ended first), the contraction-dilatancy transition (p, q),
  broken links at the end (a fraction of the sample's links), and the hydrostatic test's ev
  (from the bodies, and from the interior spheres) at its top (the p reached, 650 MPa
  within the stress tolerance); a test that is missing or failed is a "-" with a line
  saying why;
- geometry_curves.png: q against eps1 at each confinement and p against ev of the
  hydrostatic test, the specimens overlaid;
- geometry_broken_links.png: the broken links per sphere of the TEST (default
  triaxial_650) tests at their end, in a slice through the loading axis (|z - z_c| below
  one largest sphere diameter).
Usage: /usr/bin/python3 scripts/geometry_comparison.py DIR [--specimens prism,m0,m1]
       [--broken triaxial_650]"""
import argparse
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from campaign_data import MPA, Skip, load_run, read_vtp, stage_rows  # noqa: E402

CONFINEMENTS = [50, 100, 200, 500, 650]  # [MPa]


def runs_of(folder, specimens):
    """{(specimen, test): run} for every test folder there named SPECIMEN_TEST."""
    runs = {}
    for spec in specimens:
        for path in sorted(glob.glob(os.path.join(folder, f"{spec}_*", "summary.json"))):
            test = os.path.basename(os.path.dirname(path))[len(spec) + 1:]
            run = load_run(f"{spec}_{test}", os.path.dirname(path))
            if run is not None:
                runs[(spec, test)] = run
    return runs


def triaxial_row(run):
    """(peak q [MPa], eps1 at it [%] or None, transition (p, q) [MPa] or None, broken)."""
    s = run["summary"]
    rows, _ = stage_rows(run)
    q = run["curve"]["q"][rows]
    if s.get("peak_found"):
        peak, at = s["peak_q"] / MPA, 100 * s["eps1_at_peak"]
    else:
        peak, at = float(q.max()) / MPA, None
    transition = (s["transition_p"] / MPA, s["transition_q"] / MPA) \
        if s.get("transition_found") else None
    return peak, at, transition, int(s["broken_links"])


def hydrostatic_ev(run):
    """ev [%] at the top of the hydrostatic loading from the bodies (summary.json) and from
    the interior spheres (curve.csv's ev_in at the row of the largest p), and the p reached
    [MPa]"""
    s = run["summary"]
    if "ev_at_p_reached" not in s:
        raise Skip(f"{run['name']}: no p_reached in its summary")
    rows, _ = stage_rows(run)
    top = rows[int(np.argmax(run["curve"]["p"][rows]))]
    interior = 100 * float(run["curve"]["ev_in"][top])
    return 100 * s["ev_at_p_reached"], interior, s["p_reached"] / MPA


def table(runs, specimens):
    def cell(spec, test, fmt):
        run = runs.get((spec, test))
        if run is None:
            return "-"
        try:
            return fmt(run)
        except (Skip, KeyError) as e:
            print(f"geometry: {spec}_{test}: {e}")
            return "-"

    head = "| confinement | quantity | " + " | ".join(specimens) + " |\n"
    head += "|---|---|" + "---|" * len(specimens) + "\n"
    lines = []
    for c in CONFINEMENTS:
        test = f"triaxial_{c}"

        def peak(r):
            q, at, _, _ = triaxial_row(r)
            return f"{q:.0f} at {at:.2f} %" if at is not None else f"{q:.0f} (no peak)"

        def transition(r):
            t = triaxial_row(r)[2]
            return f"({t[0]:.0f}, {t[1]:.0f})" if t else "none"

        def broken(r):
            return f"{100 * triaxial_row(r)[3] / r['summary']['n_links']:.1f} %"

        for name, fmt in (("peak q [MPa], eps1", peak), ("transition (p, q) [MPa]", transition),
                          ("broken links at the end, of all", broken)):
            cells = [cell(s, test, fmt) for s in specimens]
            lines.append(f"| {c} MPa | {name} | " + " | ".join(cells) + " |")
    def ev(r):
        return "{:.2f} % (interior {:.2f} %) at {:.1f} MPa".format(*hydrostatic_ev(r))

    cells = [cell(s, "hydrostatic_650", ev) for s in specimens]
    lines.append("| hydrostatic | ev at the top (650 MPa) | " + " | ".join(cells) + " |")
    return head + "\n".join(lines) + "\n"


def draw_curves(runs, specimens, path):
    fig, axes = plt.subplots(2, 3, figsize=(13, 8))
    for ax, c in zip(axes.flat, CONFINEMENTS):
        for spec in specimens:
            run = runs.get((spec, f"triaxial_{c}"))
            if run is None:
                continue
            rows, start = stage_rows(run)
            rows = np.concatenate([[start], rows])
            cv = run["curve"]
            ax.plot(100 * cv["eps1"][rows], cv["q"][rows] / MPA, label=spec)
        ax.set_title(f"triaxial at {c} MPa")
        ax.set_xlabel("eps1 [%]")
        ax.set_ylabel("q [MPa]")
        ax.grid(alpha=0.3)
        if ax.lines:
            ax.legend()
    ax = axes.flat[-1]
    for spec in specimens:
        run = runs.get((spec, "hydrostatic_650"))
        if run is not None:
            ax.plot(100 * run["curve"]["ev"], run["curve"]["p"] / MPA, label=spec)
    ax.set_title("hydrostatic to 650 MPa and back")
    ax.set_xlabel("ev [%]")
    ax.set_ylabel("p [MPa]")
    ax.grid(alpha=0.3)
    if ax.lines:
        ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def draw_broken(runs, specimens, test, path):
    shown = [(s, runs[(s, test)]) for s in specimens if (s, test) in runs]
    if not shown:
        print(f"geometry: no {test} test to show the broken links of")
        return False
    fig, axes = plt.subplots(1, len(shown), figsize=(4.2 * len(shown), 6.5), squeeze=False)
    dots = None
    for ax, (spec, run) in zip(axes[0], shown):
        files = sorted(glob.glob(os.path.join(run["folder"], "snapshots", "spheres_*.vtp")))
        if not files:
            ax.set_title(f"{spec}: no snapshot")
            continue
        snap = read_vtp(files[-1])
        x, radius, broken = snap["points"], snap["radius"], snap["broken_links"]
        zc = 0.5 * (x[:, 2].min() + x[:, 2].max())
        near = np.abs(x[:, 2] - zc) < 2 * radius.max()
        dots = ax.scatter(1e3 * x[near, 0], 1e3 * x[near, 1], s=(3e3 * radius[near]) ** 2,
                          c=broken[near], cmap="inferno_r", vmin=0, vmax=12, linewidths=0)
        s = run["summary"]
        ax.set_title(f"{spec}: {s['broken_links']:,} broken\n(step {s['steps']:,}, "
                     f"eps1 {100 * run['curve']['eps1'][-1]:.1f} %)")
        ax.set_aspect("equal")
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("y (axial) [mm]")
    fig.subplots_adjust(wspace=0.45)
    if dots is not None:
        fig.colorbar(dots, ax=list(axes[0]), label="broken links per sphere", shrink=0.8)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("dir")
    parser.add_argument("--specimens", default="prism,m0,m1")
    parser.add_argument("--broken", default="triaxial_650")
    a = parser.parse_args()
    specimens = [s for s in a.specimens.split(",") if s]
    runs = runs_of(a.dir, specimens)
    if not runs:
        sys.exit(f"geometry: no test folder named {'|'.join(specimens)}_TEST in {a.dir}")
    with open(os.path.join(a.dir, "geometry.md"), "w") as f:
        f.write(table(runs, specimens))
    draw_curves(runs, specimens, os.path.join(a.dir, "geometry_curves.png"))
    draw_broken(runs, specimens, a.broken, os.path.join(a.dir, "geometry_broken_links.png"))
    print(os.path.join(a.dir, "geometry.md"))


if __name__ == "__main__":
    main()
