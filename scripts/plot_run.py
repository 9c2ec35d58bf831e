#!/usr/bin/python3
"""Plot a `demcrete run` folder (its curve.csv and summary.json) into DIR/plots/, each as
PNG and SVG: stress_strain (s1 versus eps1 and the lateral strains, paper figs. 12, 14),
q_eps1, p_ev (fig. 13), ev_eps1, states (interaction-state counts and broken links versus
eps1, figs. 20-21), unbalanced (the unbalanced-force ratio), stress_path (q against p, one
colour per stage: the loading path), stress_ratios (s2/s1 and s3/s1 against eps1: K0 on an
oedometric path, k on a proportional one), and overview.png with stress_strain, p_ev,
ev_eps1 and states (stress_path instead of ev_eps1 for a path of several stages); where
the folder has broken_links.csv (a disc loaded across its diameter: the splitting test),
crack_pattern and splitting_load too (scripts/crack_pattern.py). An impact run (summary.json
has "impact") gets projectile, energy, section and states instead (scripts/impact_plots.py),
and its overview.png shows those four.
Plate-based strains solid, interior strains dashed; compression positive.
Usage: /usr/bin/python3 scripts/plot_run.py DIR"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import crack_pattern  # noqa: E402
import impact_plots  # noqa: E402

STATES = ["tension", "softening", "compression_linear", "compression_hardening", "contact",
          "broken"]


def load(folder):
    with open(os.path.join(folder, "curve.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{folder}/curve.csv: no rows")
    columns = {k: [float(r[k]) for r in rows] for k in rows[0] if k != "stage"}
    columns["stage"] = [r["stage"] for r in rows]
    summary_file = os.path.join(folder, "summary.json")
    summary = json.load(open(summary_file)) if os.path.exists(summary_file) else {}
    return columns, summary


def pct(c, k):
    return [100 * v for v in c[k]]


def mpa(c, k):
    return [v / 1e6 for v in c[k]]


def stress_strain(ax, c, s):
    ax.plot(pct(c, "eps1"), mpa(c, "s1"), "tab:blue", label="eps1 (platens)")
    ax.plot(pct(c, "eps2"), mpa(c, "s1"), "tab:orange", label="eps2")
    ax.plot(pct(c, "eps3"), mpa(c, "s1"), "tab:green", label="eps3")
    ax.plot(pct(c, "eps1_in"), mpa(c, "s1"), "tab:blue", ls="--", label="eps1 (interior)")
    ax.plot(pct(c, "eps2_in"), mpa(c, "s1"), "tab:orange", ls="--", label="eps2 (interior)")
    ax.set(xlabel="strain [%] (compression > 0)", ylabel="axial stress s1 [MPa]",
           title="s1 versus axial and lateral strains")
    ax.axvline(0, color="gray", lw=0.5)
    ax.legend(fontsize=7)


def q_eps1(ax, c, s):
    ax.plot(pct(c, "eps1"), mpa(c, "q"), label="platens")
    ax.plot(pct(c, "eps1_in"), mpa(c, "q"), ls="--", label="interior")
    if "transition_q" in s:
        ax.plot([100 * s["transition_eps1"]], [s["transition_q"] / 1e6], "kv",
                label="contraction-dilatancy transition")
    ax.set(xlabel="eps1 [%]", ylabel="q = s1 - (s2 + s3)/2 [MPa]", title="deviator")
    ax.legend(fontsize=7)


def p_ev(ax, c, s):
    ax.plot(pct(c, "ev"), mpa(c, "p"), label="plates (1 - V/V0)")
    ax.plot(pct(c, "ev_in"), mpa(c, "p"), ls="--", label="interior")
    ax.set(xlabel="ev [%] (contraction > 0)", ylabel="p [MPa]", title="mean stress")
    ax.legend(fontsize=7)


def ev_eps1(ax, c, s):
    ax.plot(pct(c, "eps1"), pct(c, "ev"), label="plates")
    ax.plot(pct(c, "eps1"), pct(c, "ev_in"), ls="--", label="interior")
    ax.set(xlabel="eps1 [%]", ylabel="ev [%] (contraction > 0)", title="volumetric strain")
    ax.legend(fontsize=7)


def states(ax, c, s):
    for state in STATES:
        ax.plot(pct(c, "eps1"), c["n_" + state], label=state.replace("_", "-"))
    ax.set(xlabel="eps1 [%]", ylabel="interactions", yscale="symlog",
           title="interaction states (SPEC 4.5)")
    ax.legend(fontsize=7)


def unbalanced(ax, c, s):
    ax.plot(c["step"], c["unbalanced"], label="unbalanced-force ratio")
    ax.set(xlabel="step", ylabel="mean sphere force / mean interaction force [-]",
           yscale="log", title="quasi-static quality")


def stages(c):
    """(name, first row, last row) of each stage, in order."""
    out, start = [], 0
    for i in range(1, len(c["stage"]) + 1):
        if i == len(c["stage"]) or c["stage"][i] != c["stage"][start]:
            out.append((c["stage"][start], start, i))
            start = i
    return out


def stress_path(ax, c, s):
    for k, (name, lo, hi) in enumerate(stages(c)):
        lo = max(lo - 1, 0)  # joined to the stage before
        ax.plot(mpa(c, "p")[lo:hi], mpa(c, "q")[lo:hi], color=f"C{k % 10}", label=name)
    if "transition_q" in s:
        ax.plot([s["transition_p"] / 1e6], [s["transition_q"] / 1e6], "kv",
                label="contraction-dilatancy transition")
    ax.axhline(0, color="gray", lw=0.5)
    ax.set(xlabel="p [MPa]", ylabel="q [MPa]", title="stress path")
    if len(stages(c)) <= 12:
        ax.legend(fontsize=7)


def stress_ratios(ax, c, s):
    rows = [i for i, v in enumerate(c["s1"]) if abs(v) > 1e5]  # where s1 is not about 0
    e1 = [100 * c["eps1"][i] for i in rows]
    ax.plot(e1, [c["s2"][i] / c["s1"][i] for i in rows], label="s2 / s1")
    ax.plot(e1, [c["s3"][i] / c["s1"][i] for i in rows], ls="--", label="s3 / s1")
    ax.set(xlabel="eps1 [%]", ylabel="lateral / axial stress [-]",
           title="stress ratios (K0 on an oedometric path)")
    ax.legend(fontsize=7)


PLOTS = [("stress_strain", stress_strain), ("q_eps1", q_eps1), ("p_ev", p_ev),
         ("ev_eps1", ev_eps1), ("states", states), ("unbalanced", unbalanced),
         ("stress_path", stress_path), ("stress_ratios", stress_ratios)]


def save(fig, out, name):
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, f"{name}.{ext}"), dpi=110)
    plt.close(fig)


def impact_states(ax, c, s):
    t = [1e3 * v for v in c["time"]]
    for state in STATES:
        ax.plot(t, c["n_" + state], label=state.replace("_", "-"))
    ax.set(xlabel="time [ms]", ylabel="interactions", yscale="symlog",
           title="interaction states (SPEC 4.5)")
    ax.legend(fontsize=7)


def plot_impact(folder, c, s):
    """an impact run's plots and its overview"""
    out = os.path.join(folder, "plots")
    os.makedirs(out, exist_ok=True)
    title = f"impact, {s.get('n_particles', '?')} spheres"
    draws = [("projectile", (6, 4.5), lambda ax: impact_plots.draw_projectile(ax, c, s)),
             ("energy", (6, 4.5), lambda ax: impact_plots.draw_energy(ax, c, s)),
             ("section", (7, 4.5), lambda ax: impact_plots.draw_section(ax, folder, s)),
             ("states", (6, 4.5), lambda ax: impact_states(ax, c, s))]
    for name, size, draw in draws:
        fig, ax = plt.subplots(figsize=size)
        draw(ax)
        fig.suptitle(title, fontsize=9)
        fig.tight_layout()
        save(fig, out, name)
    fig, axes = plt.subplots(2, 2, figsize=(12, 8))
    for ax, (_, _, draw) in zip(axes.flat, draws):
        draw(ax)
    fig.suptitle(f"{folder}: {title}")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "overview.png"), dpi=110)
    plt.close(fig)
    print(out)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    folder = sys.argv[1]
    c, s = load(folder)
    if "impact" in s:
        plot_impact(folder, c, s)
        return
    out = os.path.join(folder, "plots")
    os.makedirs(out, exist_ok=True)
    title = f"{s.get('protocol', '?')}, {s.get('n_particles', '?')} spheres"
    for name, draw in PLOTS:
        fig, ax = plt.subplots(figsize=(6, 4.5))
        draw(ax, c, s)
        fig.suptitle(title, fontsize=9)
        fig.tight_layout()
        for ext in ("png", "svg"):
            fig.savefig(os.path.join(out, f"{name}.{ext}"), dpi=110)
        plt.close(fig)
    if os.path.exists(os.path.join(folder, "broken_links.csv")):
        for name, size, draw in [("crack_pattern", (6, 5.5), lambda ax: crack_pattern.draw_cracks(
                ax, folder, s)), ("splitting_load", (6, 4.5),
                                  lambda ax: crack_pattern.draw_splitting_load(ax, c, s))]:
            fig, ax = plt.subplots(figsize=size)
            draw(ax)
            fig.suptitle(title, fontsize=9)
            fig.tight_layout()
            for ext in ("png", "svg"):
                fig.savefig(os.path.join(out, f"{name}.{ext}"), dpi=110)
            plt.close(fig)
    fig, axes = plt.subplots(2, 2, figsize=(11, 8))
    third = PLOTS[6] if s.get("protocol") == "path" and len(stages(c)) > 1 else PLOTS[3]
    for ax, (_, draw) in zip(axes.flat, [PLOTS[0], PLOTS[2], third, PLOTS[4]]):
        draw(ax, c, s)
    fig.suptitle(f"{folder}: {title}")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "overview.png"), dpi=110)
    print(out)


if __name__ == "__main__":
    main()
