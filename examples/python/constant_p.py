"""A stress path the config cannot express, controlled from Python: a hydrostatic stage to
p0, then axial compression at constant mean stress p = p0, the lateral servo target set
every 100 steps to sigma3 = (3 p0 - sigma1) / 2, up to an axial strain or to q = 3 p0,
where sigma3 would have to pull. (A constant q/p through the origin is the config's
`ratio` goal; a constant p is not.)

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/constant_p.py [SPHERES] [EPS1] [OUT.png]
"""
import sys

import matplotlib.pyplot as plt

import demcrete

spheres, eps1, out = (sys.argv[1:] + [None] * 3)[:3]
p0, rate = 20e6, 100e9  # [Pa], [Pa/s]
n = int(spheres or 2000)  # fewer spheres jam earlier (docs/SAMPLE.md)
sample = demcrete.pack(n_particles=n, box=["70 mm", "140 mm", "70 mm"],
                       compacity=0.59 if n >= 2000 else 0.55)
sim = demcrete.Simulation(sample)

# hydrostatic: every plate on a servo whose target ramps to p0, set every 100 steps
target = 0.0
while target < p0 or abs(sim.measure()["p"] - p0) > 0.01 * p0:
    target = min(p0, target + rate * 100 * sim.dt)
    sim.set_axis("axial", stress=target)
    sim.set_axis("lateral", stress=target)
    sim.step(100)


# constant p: the platens at a strain rate, the lateral target following sigma1
rows = []


def constant_p(s):
    m = s.measure()
    rows.append(m)
    lateral = (3 * p0 - m["s1"]) / 2
    s.set_axis("lateral", stress=max(lateral, 0.0))
    return lateral <= 0 or m["eps1"] - rows[0]["eps1"] >= float(eps1 or 0.004)


sim.set_axis("axial", strain_rate="1 1/s")
sim.run(10**7, every=100, callback=constant_p)
e1 = [100 * (r["eps1"] - rows[0]["eps1"]) for r in rows]
fig, ax = plt.subplots(figsize=(5, 3.5), layout="constrained")
ax.plot(e1, [r["q"] / 1e6 for r in rows], label="q")
ax.plot(e1, [r["p"] / 1e6 for r in rows], label="p")
ax.set(xlabel="eps1 from the start of the shear [%]", ylabel="[MPa]")
ax.legend()
fig.savefig(out or "constant_p.png", dpi=120)
print(f"p {rows[-1]['p'] / 1e6:.2f} MPa (p0 {p0 / 1e6:g}), q {rows[-1]['q'] / 1e6:.2f} MPa: "
      f"{out or 'constant_p.png'}")
