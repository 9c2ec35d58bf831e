#!/usr/bin/python3
"""Plot the curve.csv of `demcrete run`: s1 and q versus eps1 with the lateral strain
(paper figs. 12, 14), p versus ev (fig. 13), ev versus eps1, and the interaction-state
counts versus eps1 (figs. 20-21). Plate-based strains solid, interior strains dashed.
Usage: /usr/bin/python3 scripts/plot_curve.py DIR/curve.csv [OUT.png]"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STATES = ["tension", "softening", "compression_linear", "compression_hardening", "contact",
          "broken"]


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    source = sys.argv[1]
    target = sys.argv[2] if len(sys.argv) == 3 else os.path.join(os.path.dirname(source),
                                                                  "curve.png")
    with open(source, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{source}: no rows")
    col = {k: [float(r[k]) for r in rows] for k in rows[0] if k != "stage"}
    pct = lambda k: [100 * v for v in col[k]]  # noqa: E731
    mpa = lambda k: [v / 1e6 for v in col[k]]  # noqa: E731
    fig, ax = plt.subplots(2, 2, figsize=(11, 8))
    a = ax[0][0]
    a.plot(pct("eps1"), mpa("s1"), "tab:blue", label="s1 vs eps1 (platens)")
    a.plot(pct("eps2"), mpa("s1"), "tab:orange", label="s1 vs eps2")
    a.plot(pct("eps1_in"), mpa("s1"), "tab:blue", ls="--", label="s1 vs eps1 (interior)")
    a.plot(pct("eps2_in"), mpa("s1"), "tab:orange", ls="--", label="s1 vs eps2 (interior)")
    a.plot(pct("eps1"), mpa("q"), "tab:green", label="q vs eps1")
    a.set(xlabel="strain [%] (compression > 0)", ylabel="stress [MPa]")
    a.legend(fontsize=7)
    a = ax[0][1]
    a.plot(pct("ev"), mpa("p"), label="plates (1 - V/V0)")
    a.plot(pct("ev_in"), mpa("p"), ls="--", label="interior")
    a.set(xlabel="ev [%]", ylabel="p [MPa]")
    a.legend(fontsize=7)
    a = ax[1][0]
    a.plot(pct("eps1"), pct("ev"), label="plates")
    a.plot(pct("eps1"), pct("ev_in"), ls="--", label="interior")
    a.set(xlabel="eps1 [%]", ylabel="ev [%] (contraction > 0)")
    a.legend(fontsize=7)
    a = ax[1][1]
    for s in STATES:
        a.plot(pct("eps1"), col["n_" + s], label=s.replace("_", "-"))
    a.set(xlabel="eps1 [%]", ylabel="interactions", yscale="symlog")
    a.legend(fontsize=7)
    fig.suptitle(f"{source}: {rows[0]['stage']} ... {rows[-1]['stage']}, {len(rows)} rows")
    fig.tight_layout()
    fig.savefig(target, dpi=110)
    print(target)


if __name__ == "__main__":
    main()
