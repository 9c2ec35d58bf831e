#!/usr/bin/python3
"""The Python module's overhead, measured against `demcrete bench` on the same sample:
Simulation.step(1000) from Python, run(1000, every=100, callback=f) with a trivial callback,
and reading the positions of every sphere (a storage-order view, and a sample-order copy).
Each round times the three from the same start state, in a rotating order; the medians of
the rounds and of the per-round ratios are reported (the ratios pair runs made seconds
apart, which a loaded machine's drift spoils less), in wall time and in CPU time (which
other work on the machine moves less: the bench's is its process's CPU time for STEPS
steps less that for one step, the sample and the links made alike in both). The state hashes show that Python and
the binary did the same steps. The cost of one callback is also measured where it shows:
every step of a 50-sphere sample.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_bench.py \\
        [--rounds 7] [--steps 1000] [--threads 1] [--sample FILE]  (default: the paper's 10,000)
"""
import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import demcrete


def fresh(sample):
    """the bench's setup: no plates, the time loop's default step, an affine compression"""
    sim = demcrete.Simulation(sample, settings={"time_step_safety": 0.5}, plates=False)
    (lo, hi) = sample.box
    v = np.zeros((len(sample), 3))
    v[:, 1] = -10.0 * (sample.positions[:, 1] - 0.5 * (lo[1] + hi[1]))
    sim.set_velocities(v)
    return sim


def per_call(f, calls=10_000, batches=15):
    """the median over batches of the time of one call [s]"""
    times = []
    for _ in range(batches):
        start = time.perf_counter()
        for _ in range(calls):
            f()
        times.append((time.perf_counter() - start) / calls)
    return statistics.median(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--steps", type=int, default=1000)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--sample", help="a demcrete sample file (default: pack the paper's)")
    a = parser.parse_args()
    demcrete.set_threads(a.threads)
    with tempfile.TemporaryDirectory() as scratch:
        sample_file = a.sample or os.path.join(scratch, "bench.sample")
        if not a.sample:
            demcrete.pack().save(sample_file)
        sample = demcrete.Sample.load(sample_file)
        hashes = set()

        def child_cpu():
            r = resource.getrusage(resource.RUSAGE_CHILDREN)
            return r.ru_utime + r.ru_stime

        def bench_process(steps):
            start = child_cpu()
            out = subprocess.run([demcrete.program, "bench", "--sample", sample_file, "--steps",
                                  str(steps), "--threads", str(a.threads)],
                                 capture_output=True, text=True, check=True).stdout
            return json.loads(out), child_cpu() - start

        def bench():
            report, cpu = bench_process(a.steps)
            _, cpu_one = bench_process(1)
            hashes.add(report["state_hash"])
            return report["wall_s"], cpu - cpu_one

        def timed(go):
            sim = fresh(sample)
            start, start_cpu = time.perf_counter(), time.process_time()
            go(sim)
            wall, cpu = time.perf_counter() - start, time.process_time() - start_cpu
            hashes.add(sim.state_hash())
            return wall, cpu

        def step():
            return timed(lambda sim: sim.step(a.steps))

        def run():
            return timed(lambda sim: sim.run(a.steps, every=100, callback=lambda s: None))

        kinds = [bench, step, run]
        times = {f.__name__: [] for f in kinds}
        for k in range(a.rounds):
            for f in kinds[k % 3:] + kinds[:k % 3]:
                times[f.__name__].append(f())
        sim = fresh(sample)
        view = per_call(lambda: sim.stored.positions)
        copy = per_call(lambda: sim.positions, calls=1000)
        n_links = sim.initial_links
        # one callback's cost: a 50-sphere sample called back at every step, or not
        tiny = demcrete.pack(n_particles=50, box=["10 mm", "10 mm", "10 mm"], compacity=0.3)
        small = demcrete.Simulation(tiny)
        plain, called = [], []
        for _ in range(a.rounds):
            start = time.perf_counter()
            small.step(20_000)
            plain.append(time.perf_counter() - start)
            start = time.perf_counter()
            small.run(20_000, every=1, callback=lambda s: None)
            called.append(time.perf_counter() - start)
    bench, step, run = ([w for w, _ in times[k]] for k in ("bench", "step", "run"))
    bench_cpu, step_cpu, run_cpu = ([c for _, c in times[k]] for k in ("bench", "step", "run"))
    b, s, r = (statistics.median(x) for x in (bench, step, run))
    bc, sc, rc = (statistics.median(x) for x in (bench_cpu, step_cpu, run_cpu))
    ratio = lambda x, y: statistics.median(u / v for u, v in zip(x, y)) - 1  # noqa: E731
    print(json.dumps({
        "n_particles": len(sample), "n_links": n_links, "steps": a.steps,
        "threads": a.threads, "rounds": a.rounds, "same_state_hash": len(hashes) == 1,
        "bench_wall_s": b, "step_wall_s": s, "run_callback_wall_s": r,
        "step_over_bench": s / b - 1, "run_over_step": r / s - 1,
        "step_over_bench_paired": ratio(step, bench), "run_over_step_paired": ratio(run, step),
        "bench_cpu_s": bc, "step_cpu_s": sc, "run_callback_cpu_s": rc,
        "cpu_step_over_bench": sc / bc - 1, "cpu_run_over_step": rc / sc - 1,
        "cpu_step_over_bench_paired": ratio(step_cpu, bench_cpu),
        "cpu_run_over_step_paired": ratio(run_cpu, step_cpu),
        "callback_us": (statistics.median(called) - statistics.median(plain)) / 20_000 * 1e6,
        "step_us_50_spheres": statistics.median(plain) / 20_000 * 1e6,
        "positions_view_us": view * 1e6, "positions_copy_us": copy * 1e6,
        "bench_rounds_s": bench, "step_rounds_s": step, "run_rounds_s": run,
        "bench_rounds_cpu_s": bench_cpu, "step_rounds_cpu_s": step_cpu,
        "run_rounds_cpu_s": run_cpu,
        "load_average": os.getloadavg(),
    }, indent=2))
    return 0 if len(hashes) == 1 else 1


if __name__ == "__main__":
    sys.exit(main())
