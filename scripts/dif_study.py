#!/usr/bin/python3
"""The dynamic increase factor (DIF) from inertia alone (docs/DYNAMIC.md), from a campaign
of uniaxial compression and tension tests at several strain rates
(examples/impact/dif_campaign.toml): each test's strength over the slowest test's of the
same kind and material, against the DIF curves of fib Model Code 2010 (section 5.1.11) and
CEB-FIP MC90 (compression; MC90 tension as CEB 1988 gives it). Tests whose material has the
tensile rate law (tensile_rate_law = "mc2010") form series of their own, "compression_rate_law"
and "tension_rate_law", beside inertia alone's "compression" and "tension". Writes DIR/dif.json and DIR/plots/dif.png
and prints the table. The codes' curves are divided by their value at the slowest test's
rate, as the tests are; MC90's depend on the concrete's strength, FC (48 MPa, Hanchak's).
Usage: /usr/bin/python3 scripts/dif_study.py DIR [FC_MPA]  (DIR: a `demcrete campaign` folder)"""
import json
import os
import sys
import tomllib

import numpy as np

FCO = 10e6  # Pa, the codes' reference strength


def mc2010_compression(rate):
    """fib MC2010 eq. 5.1-104/105: (rate / 30e-6)^0.014 up to 30 1/s, 0.012 (rate / 30e-6)^(1/3) above"""
    r = np.asarray(rate, dtype=float) / 30e-6
    return np.where(r * 30e-6 <= 30.0, r**0.014, 0.012 * r ** (1 / 3))


def mc2010_tension(rate):
    """fib MC2010 eq. 5.1-106/107: (rate / 1e-6)^0.018 up to 10 1/s, 0.0062 (rate / 1e-6)^(1/3) above"""
    r = np.asarray(rate, dtype=float) / 1e-6
    return np.where(r * 1e-6 <= 10.0, r**0.018, 0.0062 * r ** (1 / 3))


def mc90_compression(rate, fc):
    """CEB-FIP MC90: (rate / 30e-6)^(1.026 alpha) up to 30 1/s, gamma (rate / 30e-6)^(1/3) above,
    alpha = 1 / (5 + 9 fc / fco), log10 gamma = 6.156 alpha - 2"""
    alpha = 1.0 / (5.0 + 9.0 * fc / FCO)
    r = np.asarray(rate, dtype=float) / 30e-6
    return np.where(r * 30e-6 <= 30.0, r ** (1.026 * alpha), 10 ** (6.156 * alpha - 2) * r ** (1 / 3))


def mc90_tension(rate, fc):
    """CEB MC90: (rate / 3e-6)^(1.016 delta) up to 30 1/s, beta (rate / 3e-6)^(1/3) above,
    delta = 1 / (10 + 6 fc / fco), log10 beta = 7.11 delta - 2.33"""
    delta = 1.0 / (10.0 + 6.0 * fc / FCO)
    r = np.asarray(rate, dtype=float) / 3e-6
    return np.where(r * 3e-6 <= 30.0, r ** (1.016 * delta), 10 ** (7.11 * delta - 2.33) * r ** (1 / 3))


SERIES = ("compression", "tension", "compression_rate_law", "tension_rate_law")


def tests_of(root):
    """{series: [(rate, strength, name, peak_found)]} of the finished uniaxial tests, by rate"""
    campaign = json.load(open(os.path.join(root, "campaign.json")))
    out = {k: [] for k in SERIES}
    for t in campaign["tests"]:
        folder = os.path.join(root, t["folder"])
        if t["status"] != 0 or not os.path.exists(os.path.join(folder, "summary.json")):
            continue
        s = json.load(open(os.path.join(folder, "summary.json")))
        with open(os.path.join(folder, "config.resolved.toml"), "rb") as f:
            config = tomllib.load(f)
        protocol = config["protocol"]
        kind = {"uniaxial-compression": "compression", "uniaxial-tension": "tension"}.get(s["protocol"])
        key = "sigma_c" if kind == "compression" else "sigma_t"
        rate = protocol.get("strain_rate")  # the preset's (a loading path has none: left out)
        if kind and s.get(key) and rate is not None:
            if config.get("material", {}).get("tensile_rate_law", "none") != "none":
                kind += "_rate_law"
            out[kind].append((abs(float(rate)), s[key], t["name"], bool(s.get("peak_found", True))))
    return {k: sorted(v) for k, v in out.items()}


def analyse(root):
    tests = tests_of(root)
    result = {}
    for kind, rows in tests.items():
        if not rows:
            continue
        base = rows[0][1]
        code = mc2010_compression if kind.startswith("compression") else mc2010_tension
        result[kind] = {"reference_rate": rows[0][0], "reference_strength": base, "tests": [
            {"name": n, "strain_rate": r, "strength": s, "dif": s / base, "peak_found": found,
             "mc2010": float(code(r)) / float(code(rows[0][0]))} for r, s, n, found in rows]}
    return result


def draw(ax, result, kind, fc):
    rates = np.logspace(-1, 3, 200)
    base = result[kind]["reference_rate"] if kind in result else rates[0]
    if kind == "compression":
        codes = [(mc2010_compression, "fib MC2010", "k-"), (lambda r: mc90_compression(r, fc),
                 f"CEB-FIP MC90 (f_c {fc / 1e6:.0f} MPa)", "k--")]
    else:
        codes = [(mc2010_tension, "fib MC2010", "k-"), (lambda r: mc90_tension(r, fc),
                 f"CEB MC90 (f_c {fc / 1e6:.0f} MPa)", "k--")]
    for code, label, style in codes:
        ax.plot(rates, code(rates) / code([base])[0], style, lw=1, label=f"{label}, over {base:g} 1/s")
    for series, colour, what in ((kind, "tab:red", "inertia alone"),
                                 (kind + "_rate_law", "tab:blue", "with the MC2010 rate law")):
        if series not in result:
            continue
        t = result[series]["tests"]
        ax.plot([x["strain_rate"] for x in t], [x["dif"] for x in t], "-", color=colour)
        for found, label in ((True, f"demcrete, {what}"), (False, f"demcrete, {what}, no peak")):
            pts = [x for x in t if x["peak_found"] == found]
            if pts:
                ax.plot([x["strain_rate"] for x in pts], [x["dif"] for x in pts], "o",
                        color=colour, mfc=colour if found else "white", label=label)
    ax.set_xscale("log")
    ax.set_xlabel("strain rate [1/s]")
    ax.set_ylabel(f"DIF in {kind} [-]")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8, loc="upper left")


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    root = sys.argv[1]
    fc = float(sys.argv[2]) * 1e6 if len(sys.argv) == 3 else 48e6
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    result = analyse(root)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for ax, kind in zip(axes, ("compression", "tension")):
        draw(ax, result, kind, fc)
    fig.tight_layout()
    os.makedirs(os.path.join(root, "plots"), exist_ok=True)
    fig.savefig(os.path.join(root, "plots", "dif.png"), dpi=100)
    plt.close(fig)
    with open(os.path.join(root, "dif.json.tmp"), "w") as f:
        json.dump(result, f, indent=1)
    os.replace(os.path.join(root, "dif.json.tmp"), os.path.join(root, "dif.json"))
    for kind, r in result.items():
        print(f"{kind}: reference {r['reference_strength'] / 1e6:.2f} MPa at {r['reference_rate']:g} 1/s")
        for x in r["tests"]:
            print(f"  {x['strain_rate']:8g} 1/s  {x['strength'] / 1e6:8.2f} MPa  DIF {x['dif']:.3f}  "
                  f"MC2010 {x['mc2010']:.3f}{'' if x['peak_found'] else '  (no peak)'}")


if __name__ == "__main__":
    main()
