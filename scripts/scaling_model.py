#!/usr/bin/python3
"""The scaling model of docs/PERFORMANCE.md ("Scaling"): a step's time on P ranks of n = N/P
spheres each, from what `demcrete bench` measures on this machine and a stated network.

    T(P) = c n (1 + d(n))                       the rank's own work, its links across a
                                                boundary evaluated twice (share d)
         + m lat + g(n) b / bw                  the ghosts' states: m messages, g ghosts of b
                                                bytes each
         + k 2 lat log2(P)                      k exact reductions (a tree of latencies)

with the ghosts g(n) = a n^(2/3) and the twice-evaluated share d(n) = e n^(-1/3) of a
subdomain's surface, a and e fitted to the bench's `ghosts_per_rank_max` and
`links_twice_share`. Usage: scaling_model.py MEASURED.json, where the JSON holds the
fitted constants (written by hand from the bench runs, docs/PERFORMANCE.md)."""
import json
import math
import sys


def step_time(n, ranks, m):
    own = m["c"] * n * (1.0 + m["e"] * n ** (-1.0 / 3.0))
    neighbours = min(ranks - 1, m["neighbours"])
    halo = 0.0 if ranks == 1 else neighbours * m["latency"] + m["a"] * n ** (2.0 / 3.0) * m["b"] / m["bandwidth"]
    reductions = 0.0 if ranks == 1 else m["k"] * 2.0 * m["latency"] * math.log2(ranks)
    return own, halo + reductions


def main():
    m = json.load(open(sys.argv[1]))
    print("strong scaling: N spheres on P ranks (one thread each); efficiency against P = 1")
    for total in (1e6, 1e8):
        print(f"\nN = {total:.0e}")
        print("| P | spheres per rank | step [ms] | communication | efficiency |")
        print("|---|---|---|---|---|")
        base = sum(step_time(total, 1, m))
        for ranks in (1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024):
            n = total / ranks
            own, comm = step_time(n, ranks, m)
            t = own + comm
            print(f"| {ranks} | {n:.3g} | {1e3 * t:.3g} | {100 * comm / t:.1f} % | "
                  f"{100 * base / (ranks * t):.0f} % |")
    print("\nweak scaling: n spheres per rank")
    print("| n | P = 1 | P = 8 | P = 64 | P = 1024 | efficiency at 1024 |")
    print("|---|---|---|---|---|---|")
    for n in (2e4, 5e4):
        times = [sum(step_time(n, p, m)) for p in (1, 8, 64, 1024)]
        print(f"| {n:.0e} | " + " | ".join(f"{1e3 * t:.3g} ms" for t in times) +
              f" | {100 * times[0] / times[-1]:.0f} % |")


if __name__ == "__main__":
    main()
