#!/usr/bin/python3
"""The scaling model of docs/PERFORMANCE.md ("Scaling"): a step's time on P ranks of n = N/P
spheres each, from what `demcrete bench` measures on this machine and a stated network.

    T(P) = c(n) n (1 + d(n))                    the rank's own work (c measured per sphere-step
                                                at 10^4, 10^5, 10^6 spheres), its links across
                                                a boundary evaluated twice (share d)
         + m lat + g(n) (b / bw + h)            the ghosts' states: m messages, g ghosts of b
                                                bytes each, h to pack and unpack one
         + k 2 lat log2(P)                      k exact reductions (a tree of latencies)

with the ghosts g(n) = a n^(2/3) and the twice-evaluated share d(n) = e n^(-1/3) of a
subdomain's surface, a and e fitted to the bench's `ghosts_per_rank_max` and
`links_twice_share`. Usage: scaling_model.py MEASURED.json, where the JSON holds the
fitted constants (written by hand from the bench runs, docs/PERFORMANCE.md)."""
import json
import math
import sys


def cost_per_sphere(n, m):
    """the measured cost of a sphere-step at n spheres per rank, interpolated in log n"""
    points = m["c"]  # [[spheres, seconds], ...] increasing
    if n <= points[0][0]:
        return points[0][1]
    for (n0, c0), (n1, c1) in zip(points, points[1:]):
        if n <= n1:
            f = math.log(n / n0) / math.log(n1 / n0)
            return c0 + f * (c1 - c0)
    return points[-1][1]


def step_time(n, ranks, m):
    own = cost_per_sphere(n, m) * n * (1.0 + m["e"] * n ** (-1.0 / 3.0))
    neighbours = min(ranks - 1, m["neighbours"])
    ghosts = m["a"] * n ** (2.0 / 3.0)
    halo = 0.0 if ranks == 1 else (neighbours * m["latency"] + ghosts * m["b"] / m["bandwidth"] +
                                  ghosts * m["handling"])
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
