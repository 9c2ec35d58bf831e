#!/usr/bin/python3
"""The convergence study of docs/QUASISTATIC.md: how far the loading rate, the time step, a
platen speed ramp, the damping, density scaling and the rate control can go before the
answers move.

Every setting runs the five tests of the study (uniaxial compression and tension,
hydrostatic to 650 MPa and back, triaxial at 50 and 650 MPa) on the same samples and
material; the reference (rate multiplier 0.25, safety 0.8) runs on every sample, for the
seed scatter. A setting passes when each quantity lies within 1 % of the reference's (the
same sample) and within half the reference's seed scatter (max - min over the samples).

    /usr/bin/python3 scripts/quasistatic_study.py --demcrete build/release/demcrete \\
        --material examples/paper/calibrated.toml --out out/study \\
        --sample s1.sample --sample s2.sample --sample s3.sample [--only NAME ...] [--jobs 2]

Writes OUT/<setting>/<sample>/<test>/ (each a `demcrete run` folder), OUT/study.json (the
quantities of every run) and prints the table (markdown) with each setting's steps, wall
time, largest deviation and verdict. Runs already done (summary.json present) are reused.
The residual ev after the hydrostatic unloading is shown in brackets, not judged: it is not
among the quantities the study must keep, and it moves by 1.9 % from 0.25 to 0.125 times
the rates (it needs slower loading still). --reference names the setting the others are
compared with; with one sample the seed-scatter condition is left out (the 1 % alone).
"""
import argparse
import concurrent.futures
import json
import os
import pathlib
import subprocess
import sys

# (name, rate multiplier on today's 1 1/s and 100 GPa/s, time_step_safety, other keys)
SETTINGS = [
    ("reference", 0.25, 0.8, {}),
    ("today", 1, 0.8, {}),
    ("rate2", 2, 0.8, {}),
    ("rate4", 4, 0.8, {}),
    ("rate8", 8, 0.8, {}),
    ("safety1.2", 1, 1.2, {}),
    ("safety1.6", 1, 1.6, {}),
    ("safety1.7", 1, 1.7, {}),
    ("rate2_safety1.6", 2, 1.6, {}),
    ("rate4_safety1.6", 4, 1.6, {}),
    ("rate8_safety1.6", 8, 1.6, {}),
    ("rate4_safety1.6_damping0.5", 4, 1.6, {"material": {"damping": 0.5}}),
    ("rate4_safety1.6_damping0.15", 4, 1.6, {"material": {"damping": 0.15}}),
    ("rate4_density_scaling", 4, 0.8, {"simulation": {"density_scaling": True}}),
    ("rate8_safety1.6_rate_control", 8, 1.6, {"protocol": {"unbalanced_max": 0.01}}),
    ("safety1.4", 1, 1.4, {}),
    ("rate2_safety1.4", 2, 1.4, {}),
    ("rate2_ramp", 2, 0.8, {"protocol": {"speed_ramp_transits": 5}}),
    ("rate2_safety1.6_ramp", 2, 1.6, {"protocol": {"speed_ramp_transits": 5}}),
    ("rate4_safety1.6_ramp", 4, 1.6, {"protocol": {"speed_ramp_transits": 5}}),
    ("rate8_safety1.6_ramp", 8, 1.6, {"protocol": {"speed_ramp_transits": 5}}),
    # the slow tests (uniaxial compression, the hydrostatic unloading) at a longer step, and
    # the reference's own convergence at half its rate
    ("rate0.25_safety1.6", 0.25, 1.6, {"tests": ["uniaxial_compression", "uniaxial_tension",
                                                 "hydrostatic_650"]}),
    ("rate0.25_safety1.2", 0.25, 1.2, {"tests": ["uniaxial_compression", "hydrostatic_650"]}),
    ("rate0.125", 0.125, 0.8, {"tests": ["uniaxial_compression", "hydrostatic_650"]}),
    ("rate0.5_safety1.6", 0.5, 1.6, {"tests": ["uniaxial_compression", "hydrostatic_650"]}),
    # per test: the confirmation on 10,000 spheres (docs/QUASISTATIC.md), where a reference
    # at 0.25 for the triaxial tests would take hours: today's rates for those (within 0.1 %
    # of the reference on the quick set), the reference's for the others
    ("reference_10k", 1, 0.8, {"rate_of": {"uniaxial_compression": 0.25,
                                           "hydrostatic_650": 0.25}}),
    ("new_defaults", 2, 1.6, {"rate_of": {"uniaxial_compression": 0.25}}),
    ("compression0.5_safety1.6", 0.5, 1.6, {"tests": ["uniaxial_compression"]}),
]

# (test, protocol keys at multiplier 1); tension keeps its rate (it is the rate-sensitive
# test: docs/PROTOCOLS.md), the others scale theirs
TESTS = [
    ("uniaxial_compression", {"type": "uniaxial-compression", "strain_rate": 1.0,
                              "peak_fraction": 0.5, "axial_strain_limit": 0.02}),
    ("uniaxial_tension", {"type": "uniaxial-tension", "strain_rate": None, "peak_fraction": 0.5}),
    ("hydrostatic_650", {"type": "hydrostatic", "p_max": 650e6, "pressure_rate": 100e9,
                         "unload": True}),
    ("triaxial_50", {"type": "triaxial", "confinement": 50e6, "pressure_rate": 100e9,
                     "strain_rate": 1.0, "axial_strain_limit": 0.04}),
    ("triaxial_650", {"type": "triaxial", "confinement": 650e6, "pressure_rate": 100e9,
                      "strain_rate": 1.0, "axial_strain_limit": 0.03}),
]

# (label, test, summary key or a function of the summary)
def stage_end(summary, name, key):
    for s in summary["stages"]:
        if s["name"] == name:
            return s["end"][key]
    return float("nan")

QUANTITIES = [
    ("E", "uniaxial_compression", lambda s: s["young"]),
    ("nu", "uniaxial_compression", lambda s: s["poisson"]),
    ("sigma_c", "uniaxial_compression", lambda s: s["sigma_c"]),
    ("sigma_t", "uniaxial_tension", lambda s: s["sigma_t"]),
    ("ev_650", "hydrostatic_650", lambda s: s["ev_at_p_reached"]),
    # not one of the issue's quantities: shown, not judged (INFORMATIVE)
    ("ev_unloaded", "hydrostatic_650", lambda s: stage_end(s, "unloading", "ev")),
    ("q_peak_50", "triaxial_50", lambda s: s["peak_q"]),
    ("p_transition_50", "triaxial_50", lambda s: s["transition_p"]),
    ("q_transition_50", "triaxial_50", lambda s: s["transition_q"]),
    ("q_peak_650", "triaxial_650", lambda s: s["peak_q"]),
    ("p_transition_650", "triaxial_650", lambda s: s["transition_p"]),
    ("q_transition_650", "triaxial_650", lambda s: s["transition_q"]),
]


INFORMATIVE = {"ev_unloaded"}


def toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return json.dumps(v)
    return repr(v)


def config_text(sample, material, rate, safety, extra, name, test):
    rate = extra.get("rate_of", {}).get(name, rate)
    protocol = dict(test)
    if protocol.get("strain_rate", 0) is None:
        protocol.pop("strain_rate")  # the preset's own (tension: 0.25 1/s)
    elif "strain_rate" in protocol:
        protocol["strain_rate"] = protocol["strain_rate"] * rate
    if "pressure_rate" in protocol:
        protocol["pressure_rate"] = protocol["pressure_rate"] * rate
    protocol.update(extra.get("protocol", {}))
    tables = {
        "sample": {"file": str(sample), "mean_links": 12},
        "material": {"file": str(material), **extra.get("material", {})},
        "protocol": protocol,
        "simulation": {"time_step_safety": safety, **extra.get("simulation", {})},
        "output": {"snapshots": False, "checkpoint_interval": 0},
    }
    return "".join(
        f"[{t}]\n" + "".join(f"{k} = {toml_value(v)}\n" for k, v in kv.items()) + "\n"
        for t, kv in tables.items())


def run_one(demcrete, folder, text):
    summary = folder / "summary.json"
    if summary.exists():
        return json.loads(summary.read_text())
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "study.toml").write_text(text)
    env = dict(os.environ, OMP_NUM_THREADS="1")
    p = subprocess.run([demcrete, "run", str(folder / "study.toml"), "--out", str(folder / "run"),
                        "--threads", "1"], env=env, capture_output=True, text=True)
    if p.returncode != 0:
        return {"failed": p.returncode, "error": p.stderr.strip().splitlines()[-1:]}
    s = json.loads((folder / "run" / "summary.json").read_text())
    summary.write_text(json.dumps(s))
    return s


def main():
    a = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    a.add_argument("--demcrete", required=True)
    a.add_argument("--material", required=True)
    a.add_argument("--sample", action="append", required=True)
    a.add_argument("--out", required=True)
    a.add_argument("--only", action="append", default=[])
    a.add_argument("--jobs", type=int, default=2)
    a.add_argument("--reference", default="reference",
                   help="the setting the others are compared with (run on every sample)")
    o = a.parse_args()
    out = pathlib.Path(o.out)
    samples = [pathlib.Path(s).resolve() for s in o.sample]
    material = pathlib.Path(o.material).resolve()
    work = []
    for name, rate, safety, extra in SETTINGS:
        if o.only and name not in o.only and name != o.reference:
            continue
        for k, sample in enumerate(samples):
            if k > 0 and name != o.reference:
                continue
            for test, protocol in TESTS:
                if "tests" in extra and test not in extra["tests"]:
                    continue
                folder = out / name / sample.stem / test
                work.append(((name, sample.stem, test), folder,
                             config_text(sample, material, rate, safety, extra, test,
                                         protocol)))
    # the longest first (the reference's triaxial tests), for a short tail
    work.sort(key=lambda w: (w[0][0] != o.reference, "triaxial" not in w[0][2]))
    results = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=o.jobs) as pool:
        futures = {pool.submit(run_one, o.demcrete, f, t): key for key, f, t in work}
        for fut in concurrent.futures.as_completed(futures):
            key = futures[fut]
            results[key] = fut.result()
            print("done", *key, file=sys.stderr, flush=True)
    table = {}
    for (name, stem, test), s in results.items():
        table.setdefault(name, {}).setdefault(stem, {})[test] = s
    (out / "study.json").write_text(json.dumps(
        {n: {st: {t: s for t, s in tests.items()} for st, tests in v.items()}
         for n, v in table.items()}))
    print_table(table, samples[0].stem, [s.stem for s in samples], o.reference)


def quantity(summaries, test, f):
    s = summaries.get(test)
    if not s or "failed" in s:
        return float("nan")
    try:
        return float(f(s))
    except (KeyError, TypeError):
        return float("nan")


def print_table(table, first, stems, reference="reference"):
    ref = table[reference]
    scatter = {}
    for label, test, f in QUANTITIES:
        values = [quantity(ref[st], test, f) for st in stems if st in ref]
        scatter[label] = (max(values) - min(values)) if len(values) > 1 else float("nan")
    header = ["setting", "steps", "wall [s]"] + [q[0] for q in QUANTITIES] + ["worst", "verdict"]
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for name, rate, safety, extra in SETTINGS:
        if name not in table or first not in table[name]:
            continue
        runs = table[name][first]
        steps = sum(s.get("steps", 0) for s in runs.values())
        wall = sum(s.get("wall_s", 0) for s in runs.values())
        cells, worst, ok = [], 0.0, True
        for label, test, f in QUANTITIES:
            if test not in runs:  # a setting of some tests only
                cells.append("")
                continue
            v = quantity(runs, test, f)
            r = quantity(ref[first], test, f)
            dev = (v - r) / abs(r) if r else float("nan")
            if name == reference:
                cells.append(f"{v:.4g}")
                continue
            # one sample: no seed scatter here, the 1 % alone
            half = 0.5 * scatter[label]
            within = abs(dev) <= 0.01 and (half != half or abs(v - r) <= half)
            cells.append(f"{100 * dev:+.2f}%" + ("" if within else " x"))
            if label in INFORMATIVE:
                cells[-1] = f"({cells[-1]})"
                continue
            ok = ok and within
            worst = max(worst, abs(dev)) if dev == dev else float("inf")
        verdict = "pass" if ok else "fail"
        print(f"| {name} | {steps} | {wall:.0f} | " + " | ".join(cells) +
              f" | {100 * worst:.2f}% | {verdict} |" if name != reference else
              f"| {name} | {steps} | {wall:.0f} | " + " | ".join(cells) + " | | reference |")
    print()
    print("| seed scatter (max - min over " + ", ".join(stems) + ") | | | " +
          " | ".join(f"{100 * scatter[q[0]] / abs(quantity(ref[first], q[1], q[2])):.2f}%"
                     for q in QUANTITIES) + " | | |")


if __name__ == "__main__":
    main()
