"""Post-processing from links(): after a uniaxial compression past its peak, the link
states and the broken links against their orientation (the angle to the loading axis y),
as rose plots. Links broken and compacted away (their spheres parted) are no longer listed:
they are the initial links missing at the end.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/link_rose.py [SPHERES] [OUT.png]
"""
import sys

import matplotlib.pyplot as plt
import numpy as np

import demcrete

spheres, out = (sys.argv[1:] + [None] * 2)[:2]
n = int(spheres or 2000)  # fewer spheres jam earlier (docs/SAMPLE.md)
sample = demcrete.pack(n_particles=n, box=["70 mm", "140 mm", "70 mm"],
                       compacity=0.59 if n >= 2000 else 0.55)
sim = demcrete.Simulation(sample)
sim.set_axis("lateral", removed=True)
sim.set_axis("axial", strain_rate="1 1/s")
start = sim.links()
peak = [0.0]


def past_peak(s):  # stop at 80 % of the peak axial stress (past the start-up transient)
    m = s.measure()
    peak[0] = max(peak[0], m["s1"])
    return m["eps1"] > 2e-4 and m["s1"] < 0.8 * peak[0]


sim.run(10**7, every=200, callback=past_peak)
now = sim.links()


def key(links):  # a link by its two spheres, either way round
    return np.minimum(links["a"], links["b"]) * len(sample) + np.maximum(links["a"], links["b"])


gone = ~np.isin(key(start), key(now))  # broken and compacted away
broken = np.concatenate([start["normal"][gone, 1], now["normal"][now["broken"], 1]])
bins = np.linspace(0, np.pi / 2, 10)  # the angle to y, mirrored onto [0, pi]


def rose(ax, angles, bottom=0, **style):
    counts, _ = np.histogram(angles, bins)
    for left in (bins[:-1], np.pi - bins[1:]):
        ax.bar(left, counts, width=np.diff(bins), align="edge", bottom=bottom, **style)
        style.pop("label", None)
    return bottom + counts


fig, axes = plt.subplots(1, 2, subplot_kw={"projection": "polar"}, figsize=(9, 4.5))
angle = np.arccos(np.abs(now["normal"][:, 1]))
bottom = 0
for i, name in enumerate(("compression-linear", "compression-hardening", "tension", "softening")):
    chosen = (now["state"] == demcrete.STATES.index(name)) & ~now["broken"]
    bottom = rose(axes[0], angle[chosen], bottom, label=name, color=f"C{i}")
rose(axes[1], np.arccos(np.abs(broken)), color="0.3")
for ax, title in zip(axes, ("intact links by state", f"{len(broken)} broken links")):
    ax.set(thetamin=0, thetamax=180, theta_zero_location="N", title=title)
fig.legend(loc="lower center", ncol=4, fontsize="small")
fig.savefig(out or "link_rose.png", dpi=120)
print(f"{len(broken)} broken links of {len(start['a'])}, peak {peak[0] / 1e6:.1f} MPa: "
      f"{out or 'link_rose.png'}")
