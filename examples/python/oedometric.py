"""An oedometric test from Python: every plate seated at 1 MPa, then the lateral plates fixed
and the platens driven at a strain rate; sigma1, sigma3 and K0 = sigma3 / sigma1 recorded
every 100 steps and plotted.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/oedometric.py [SPHERES] [EPS1] [OUT.png]
"""
import sys

import matplotlib.pyplot as plt
import numpy as np

import demcrete

spheres, eps1, out = (sys.argv[1:] + [None] * 3)[:3]
n = int(spheres or 2000)  # fewer spheres jam earlier (docs/SAMPLE.md)
sample = demcrete.pack(n_particles=n, box=["70 mm", "140 mm", "70 mm"],
                       compacity=0.59 if n >= 2000 else 0.55)
sim = demcrete.Simulation(sample)
for axis in ("axial", "lateral"):  # seating: each plate on a 1 MPa stress servo
    sim.set_axis(axis, stress="1 MPa")
while abs(sim.measure()["p"] - 1e6) > 1e4:
    sim.step(100)
sim.set_axis("lateral", fixed=True)
sim.set_axis("axial", strain_rate="1 1/s")
rows = []
sim.run(10**7, every=100, callback=lambda s: rows.append(s.measure())
        or rows[-1]["eps1"] >= float(eps1 or 0.003))
e1, s1, s2, s3 = (np.array([r[k] for r in rows]) for k in ("eps1", "s1", "s2", "s3"))
lateral = 0.5 * (s2 + s3)
fig, (stress, k0) = plt.subplots(1, 2, figsize=(9, 3.5), layout="constrained")
stress.plot(100 * e1, s1 / 1e6, label="sigma1")
stress.plot(100 * e1, lateral / 1e6, label="sigma3")
stress.set(xlabel="eps1 [%]", ylabel="stress [MPa]")
stress.legend()
k0.plot(100 * e1, lateral / s1)
k0.set(xlabel="eps1 [%]", ylabel="K0 = sigma3 / sigma1")
fig.savefig(out or "oedometric.png", dpi=120)
print(f"K0 = {lateral[-1] / s1[-1]:.3f} at eps1 = {100 * e1[-1]:.3f} %: {out or 'oedometric.png'}")
