#!/usr/bin/env python3
"""Writes a LAMMPS data file and input on the links of a demcrete sample, for one of two laws.

Usage: lammps_bonds.py SAMPLE GAMMA DT NSTEPS STRAIN_RATE OUTDIR [LAW]
The pairs are demcrete's links: every pair with D <= GAMMA (R_a + R_b) (the test
demcrete's link detection applies, on squared distances). Their velocities start as
demcrete bench's affine axial compression, v_y = -rate (y - y_c). Prints the pair count.
LAW (default bonds):
  bonds     plain harmonic bonds (in.bonds): each bond has its own type, at rest at its
            initial length r0 = D, with the link's normal stiffness Kn = alpha E R_avg
            (E = 25 GPa, alpha = 1: demcrete's defaults) as LAMMPS' harmonic K = Kn / 2
            (E = K (r - r0)^2); the atoms carry one mass, that of the mean sphere (density
            2400), and are moved by velocity Verlet (fix nve).
  granular  LAMMPS' frictional contact law with rolling and twisting (in.granular: pair
            style granular, hooke normal, linear_history tangential with its Coulomb cap,
            sds rolling, marshall twisting), the contact law of LAMMPS nearest to a link's
            work. Every sphere's contact diameter is GAMMA times its diameter, so that at
            the start two spheres touch where demcrete links them (LAMMPS tests D < the sum
            of the radii, demcrete D <= it: a pair exactly at the limit may differ; the
            input prints LAMMPS' own count, twice the pairs, at the first and last step).
            Each sphere keeps its true mass (density 2400 / GAMMA^3 on the larger
            diameter; nve/sphere's moment of inertia is then GAMMA^2 too large, which
            changes no cost). The stiffnesses are small, so that the spheres hardly move
            from the affine start and every contact stays on the sticking branch, as
            demcrete's links stay in their common case.
A measurement tool for docs/PERFORMANCE.md (scripts/compare_lammps.sh).
"""
import math
import os
import sys

import numpy as np
from scipy.spatial import cKDTree

YOUNG, ALPHA, DENSITY = 25e9, 1.0, 2400.0


def read_sample(path):
    with open(path) as f:
        lines = f.read().split("\n")
    if not lines[0].startswith("demcrete-sample 1"):
        sys.exit(f"{path}: not a demcrete sample file (version 1)")
    box = [float(v) for v in lines[1].split()[1:]]
    count = int(lines[3].split()[1])
    rows = np.array([[float(v) for v in line.split()] for line in lines[4:4 + count]])
    return np.array(box), rows[:, :3], rows[:, 3]


def bonds_within(x, r, gamma):
    tree = cKDTree(x)
    pairs = tree.query_pairs(gamma * 2.0 * r.max() * (1 + 1e-9), output_type="ndarray")
    a, b = np.minimum(pairs[:, 0], pairs[:, 1]), np.maximum(pairs[:, 0], pairs[:, 1])
    d = x[b] - x[a]
    d2 = d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1] + d[:, 2] * d[:, 2]
    s = gamma * (r[a] + r[b])
    keep = d2 <= s * s
    order = np.lexsort((b[keep], a[keep]))
    return a[keep][order], b[keep][order], np.sqrt(d2[keep][order])


def write_box(f, lo, hi):
    """The data file's box: the sample's, 5 % wider on each side (boundary s s s shrinks it)."""
    margin = 0.05 * (hi - lo)
    for k, axis in enumerate("xyz"):
        f.write(f"{lo[k] - margin[k]:.17g} {hi[k] + margin[k]:.17g} {axis}lo {axis}hi\n")


def write_bonds(sample, x, r, a, b, r0, gamma, dt, nsteps, rate, lo, hi, out):
    kn = ALPHA * YOUNG * 0.5 * (r[a] + r[b])
    mass = DENSITY * 4.0 / 3.0 * math.pi * float(np.mean(r ** 3))
    with open(os.path.join(out, "bonds.data"), "w") as f:
        f.write(f"harmonic bonds on the links of {os.path.basename(sample)}\n\n")
        f.write(f"{len(x)} atoms\n{len(a)} bonds\n1 atom types\n{len(a)} bond types\n")
        write_box(f, lo, hi)
        f.write(f"\nMasses\n\n1 {mass:.17g}\n\nBond Coeffs\n\n")
        for k in range(len(a)):
            f.write(f"{k + 1} {0.5 * kn[k]:.17g} {r0[k]:.17g}\n")
        f.write("\nAtoms # bond\n\n")
        for i in range(len(x)):
            f.write(f"{i + 1} 1 1 {x[i, 0]:.17g} {x[i, 1]:.17g} {x[i, 2]:.17g}\n")
        f.write("\nBonds\n\n")
        for k in range(len(a)):
            f.write(f"{k + 1} {k + 1} {a[k] + 1} {b[k] + 1}\n")
    y_centre = 0.5 * (lo[1] + hi[1])
    cutoff = 2.0 * gamma * 2.0 * r.max()
    with open(os.path.join(out, "in.bonds"), "w") as f:
        f.write(f"""# plain harmonic bonds on demcrete's links, {nsteps} steps (scripts/compare_lammps.sh)
units si
atom_style bond
boundary s s s
atom_modify map array
special_bonds lj/coul 1.0 1.0 1.0
bond_style harmonic
read_data bonds.data
pair_style none
neighbor {0.1 * r.min():.6g} bin
neigh_modify every 1 delay 0 check yes
comm_modify cutoff {cutoff:.6g}
variable vy atom -{rate:.17g}*(y-{y_centre:.17g})
velocity all set 0.0 v_vy 0.0 units box
fix integrate all nve
timestep {dt:.17g}
thermo_style custom step time ebond
thermo {nsteps}
run {nsteps}
""")


def write_granular(x, r, gamma, dt, nsteps, rate, lo, hi, out):
    with open(os.path.join(out, "granular.data"), "w") as f:
        f.write(f"spheres of contact diameter gamma x their diameter (gamma {gamma:.17g})\n\n")
        f.write(f"{len(x)} atoms\n1 atom types\n")
        write_box(f, lo, hi)
        f.write("\nAtoms # sphere\n\n")
        density = DENSITY / gamma ** 3  # the true mass on the contact diameter
        for i in range(len(x)):
            # atom-ID atom-type diameter density x y z
            f.write(f"{i + 1} 1 {2.0 * gamma * r[i]:.17g} {density:.17g} "
                    f"{x[i, 0]:.17g} {x[i, 1]:.17g} {x[i, 2]:.17g}\n")
    y_centre = 0.5 * (lo[1] + hi[1])
    with open(os.path.join(out, "in.granular"), "w") as f:
        f.write(f"""# LAMMPS' granular contact law on demcrete's links, {nsteps} steps (scripts/compare_lammps.sh)
units si
atom_style sphere
boundary s s s
atom_modify map array
comm_modify vel yes
read_data granular.data
pair_style granular
pair_coeff * * hooke 100.0 0.0 tangential linear_history 50.0 0.0 0.5 rolling sds 5.0 0.0 0.1 twisting marshall
neighbor {0.1 * r.min():.6g} bin
neigh_modify every 1 delay 0 check yes
variable vy atom -{rate:.17g}*(y-{y_centre:.17g})
velocity all set 0.0 v_vy 0.0 units box
fix integrate all nve/sphere
timestep {dt:.17g}
compute touching all contact/atom
compute contacts all reduce sum c_touching
thermo_style custom step time c_contacts
thermo {nsteps}
run {nsteps}
""")


def main():
    if len(sys.argv) not in (7, 8):
        sys.exit(__doc__)
    sample, gamma, dt, nsteps, rate, out = sys.argv[1:7]
    law = sys.argv[7] if len(sys.argv) == 8 else "bonds"
    if law not in ("bonds", "granular"):
        sys.exit(f"lammps_bonds.py: LAW = {law!r}: allowed: bonds or granular")
    gamma, dt, nsteps, rate = float(gamma), float(dt), int(nsteps), float(rate)
    box, x, r = read_sample(sample)
    a, b, r0 = bonds_within(x, r, gamma)
    lo, hi = box[:3], box[3:]
    os.makedirs(out, exist_ok=True)
    if law == "bonds":
        write_bonds(sample, x, r, a, b, r0, gamma, dt, nsteps, rate, lo, hi, out)
    else:
        write_granular(x, r, gamma, dt, nsteps, rate, lo, hi, out)
    print(len(a))


if __name__ == "__main__":
    main()
