#!/usr/bin/python3
"""Write DIR/report.html for a `demcrete calibrate` folder, from DIR/calibration.json: the
targets against what the calibrated material achieves, the material before and after,
the verification runs' curves beside the targets (uniaxial compression and tension,
hydrostatic, triaxial with its contraction-dilatancy transition), per stage the
optimisation path, its evaluations and its sensitivity matrix, and the check on a bigger
sample where there is one. A file the JSON names but that is missing gets a note.
Self-contained: every image is embedded. A script in the page records how many images
loaded (body data-images-ok).
Usage: /usr/bin/python3 scripts/calibration_report.py DIR"""
import html
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from report import IMAGES_SCRIPT, figure_uri, read_csv, write_atomically  # noqa: E402  (this folder)

# the columns of a target curve
COLUMNS = {"hydrostatic_curve": ("ev", "p"), "triaxial_curve": ("eps1", "eps2", "s1", "confinement")}
# name: (label, unit, scale from SI), in the order of the tables
UNITS = {"young": ("E", "GPa", 1e-9), "poisson": ("nu", "", 1),
         "sigma_c": ("sigma_c", "MPa", 1e-6), "sigma_t": ("sigma_t", "MPa", 1e-6),
         "hydrostatic_rms": ("hydrostatic RMS", "%", 100), "mean_pressure": ("mean p", "MPa", 1e-6),
         "transition_q": ("transition q", "MPa", 1e-6), "transition_p": ("transition p", "MPa", 1e-6),
         "transition_eps1": ("transition eps1", "%", 100)}


def is_num(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def label(name, unit=True):
    text, u, _ = UNITS.get(name, (name, "", 1))
    return html.escape(f"{text} [{u}]" if u and unit else text)


def num(v, name=None):
    """v for a table, in the unit of the quantity called name."""
    scale = UNITS.get(name, ("", "", 1))[2]
    if not is_num(v):
        return "" if v is None else html.escape(str(v))
    return str(v) if isinstance(v, int) and scale == 1 else f"{v * scale:.4g}"


def percent(name, e):
    if not is_num(e):
        return ""
    return f"{100 * e:.2f}" if name == "hydrostatic_rms" else f"{100 * e:+.2f}"


def ordered(names):
    """Known names in table order, then the others as they came."""
    names, known = list(dict.fromkeys(names)), list(UNITS)
    return sorted(names, key=lambda n: known.index(n) if n in known else len(known))


def legend(*axes):
    for ax in axes:
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)


def guarded(notes, what, fn, *args):
    """fn(*args), or None with a note for the page when its input is missing or unusable."""
    try:
        return fn(*args)
    except OSError as e:
        notes.append(f"{what}: {e.filename}: {e.strerror}")
    except (KeyError, ValueError, IndexError) as e:
        notes.append(f"{what}: {'no column ' if isinstance(e, KeyError) else ''}{e}")
    return None


def uniaxial_figure(sim, targets, tension):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.plot(100 * sim["eps1"], sim["s1"] / 1e6, label="s1 vs eps1 (axial)")
    if "eps2" in sim and not tension:
        ax.plot(100 * sim["eps2"], sim["s1"] / 1e6, label="s1 vs eps2 (lateral)")
    strength = targets.get("sigma_t" if tension else "sigma_c")
    if is_num(strength):
        ax.axhline((-strength if tension else strength) / 1e6, color="k", ls="--", lw=1,
                   label="target -sigma_t" if tension else "target sigma_c")
    if not tension and is_num(targets.get("young")) and targets["young"] > 0:
        top = 0.5 * (strength if is_num(strength) else max(sim["s1"]))
        ax.plot([0, 100 * top / targets["young"]], [0, top / 1e6], "k:", label="target E")
    ax.set(xlabel="strain [%]", ylabel="s1 [MPa]",
           title="uniaxial tension" if tension else "uniaxial compression")
    legend(ax)
    return figure_uri(fig)


def hydrostatic_figure(sim, target, rms):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.plot(100 * sim["ev"], sim["p"] / 1e6, label="calibrated")
    if target:
        ax.plot(100 * target["ev"], target["p"] / 1e6, "k:", marker=".", label="target")
    extra = f" (RMS error {100 * rms:.2f} %)" if is_num(rms) else ""
    ax.set(xlabel="ev [%]", ylabel="p [MPa]", title="hydrostatic" + extra)
    legend(ax)
    return figure_uri(fig)


def triaxial_figure(sim, target, targets, achieved):
    fig, (aq, av) = plt.subplots(1, 2, figsize=(11, 4.5))
    aq.plot(100 * sim["eps1"], sim["q"] / 1e6, label="calibrated")
    av.plot(100 * sim["eps1"], 100 * sim["ev"], label="calibrated")
    if target:
        aq.plot(100 * target["eps1"], (target["s1"] - target["confinement"]) / 1e6, "k:",
                label="target (s1 - confinement)")
        av.plot(100 * target["eps1"], 100 * (target["eps1"] + 2 * target["eps2"]), "k:",
                label="target (eps1 + 2 eps2)")
    for src, color, marker, name in ((achieved, "C0", "o", "calibrated transition"),
                                     (targets, "k", "x", "target transition")):
        eps1, q = src.get("transition_eps1"), src.get("transition_q")
        if is_num(eps1):
            av.axvline(100 * eps1, color=color, ls="--", lw=1, label=name)
            if is_num(q):
                aq.plot([100 * eps1], [q / 1e6], marker, color=color, ms=9, mfc="none", label=name)
        elif is_num(q):
            aq.axhline(q / 1e6, color=color, ls="--", lw=1, label=name + " q")
    aq.set(xlabel="eps1 [%]", ylabel="q [MPa]", title="triaxial: deviator")
    av.set(xlabel="eps1 [%]", ylabel="ev [%]", title="triaxial: volumetric strain")
    legend(aq, av)
    return figure_uri(fig)


def normalised(xs, bounds):
    """xs mapped to [0, 1] in bounds (their own range without), in log when they span > 10x."""
    lo, hi = bounds if bounds and len(bounds) == 2 else (min(xs), max(xs))
    logs = lo > 0 and hi / lo > 10 and min(xs) > 0
    f = math.log if logs else (lambda v: v)
    span = (f(hi) - f(lo)) or 1
    return [(f(v) - f(lo)) / span for v in xs], logs


def path_figure(stage):
    evals, best = stage["evaluations"], stage.get("best")
    idx = [e.get("index", k) for k, e in enumerate(evals)]
    fig, (ao, ap) = plt.subplots(1, 2, figsize=(11, 4))
    obj = [(i, e["objective"], e.get("cached")) for i, e in zip(idx, evals)
           if is_num(e.get("objective"))]
    ao.plot([i for i, _, _ in obj], [o for _, o, _ in obj], "o-", ms=3, label="objective")
    ao.plot([i for i, _, c in obj if c], [o for _, o, c in obj if c], "s", mfc="none",
            color="C2", label="cached")
    if is_num(best) and 0 <= best < len(evals) and is_num(evals[best].get("objective")):
        ao.plot([idx[best]], [evals[best]["objective"]], "r*", ms=14, label="best")
    if obj and all(o > 0 for _, o, _ in obj):
        ao.set_yscale("log")
    ao.set(xlabel="evaluation", ylabel="objective", title="objective")
    for p in stage.get("free", []):
        pts = [(i, e["parameters"][p]) for i, e in zip(idx, evals)
               if is_num(e.get("parameters", {}).get(p))]
        if pts:
            ys, logs = normalised([v for _, v in pts], stage.get("bounds", {}).get(p))
            ap.plot([i for i, _ in pts], ys, "o-", ms=3, label=p + (" (log)" if logs else ""))
    ap.set(xlabel="evaluation", ylabel="position in bounds", ylim=(-0.05, 1.05),
           title="free parameters")
    legend(ao, ap)
    return figure_uri(fig)


def targets_table(cal, achieved, errors, met, beside=None):
    targets = cal.get("targets", {})
    names = [n for n in targets if not n.endswith("_curve")] + list(achieved)
    if "hydrostatic_curve" in targets:
        names.append("hydrostatic_rms")
    out = ["<table><tr><th>target</th><th>wanted</th><th>achieved</th>"
           + ("<th>on the calibration sample</th>" if beside is not None else "")
           + "<th>error [%]</th><th>met</th></tr>"]
    for n in ordered(names):
        wanted = num(targets.get(n), n)
        if n == "hydrostatic_rms" and "hydrostatic_curve" in targets:
            wanted = "curve " + html.escape(os.path.basename(str(targets["hydrostatic_curve"])))
        tol = cal.get("curve_tolerance" if n == "hydrostatic_rms" else "check_tolerance")
        ok = abs(errors[n]) <= tol if is_num(errors.get(n)) and is_num(tol) else met.get(n)
        verdict = "" if ok is None else "<td class='met'>yes" if ok else "<td class='unmet'>no"
        out.append(f"<tr><td>{label(n)}</td><td>{wanted}</td><td>{num(achieved.get(n), n)}</td>"
                   + (f"<td>{num(beside.get(n), n)}</td>" if beside is not None else "")
                   + f"<td>{percent(n, errors.get(n))}</td>{verdict or '<td>'}</td></tr>")
    return out + ["</table>"]


def evaluations_table(stage):
    evals, best = stage["evaluations"], stage.get("best")
    params = list(dict.fromkeys(list(stage.get("free", []))
                                + [k for e in evals for k in e.get("parameters", {})]))
    values = ordered(k for e in evals for k in e.get("values", {}))
    errors = ordered(k for e in evals for k in e.get("errors", {}))
    out = ["<div class='wide'><table><tr><th>#</th>"
           + "".join(f"<th>{html.escape(p)}</th>" for p in params)
           + "".join(f"<th>{label(v)}</th>" for v in values)
           + "".join(f"<th>error {label(v, unit=False)} [%]</th>" for v in errors)
           + "<th>objective</th><th>cached</th><th>wall [s]</th></tr>"]
    for k, e in enumerate(evals):
        wall = f"{e['wall_s']:.1f}" if is_num(e.get("wall_s")) else ""
        out.append(f"<tr{' class=best' if k == best else ''}><td>{num(e.get('index'))}</td>"
                   + "".join(f"<td>{num(e.get('parameters', {}).get(p))}</td>" for p in params)
                   + "".join(f"<td>{num(e.get('values', {}).get(v), v)}</td>" for v in values)
                   + "".join(f"<td>{percent(v, e.get('errors', {}).get(v))}</td>" for v in errors)
                   + f"<td>{num(e.get('objective'))}</td><td>{'yes' if e.get('cached') else 'no'}"
                   f"</td><td>{wall}</td></tr>")
    return out + ["</table></div>"]


def stage_section(stage, n):
    name = html.escape(f"{stage.get('name', f'stage {n}')} (pass {stage.get('pass', 1)})")
    message = html.escape(str(stage.get("message", "")))
    if stage.get("status") == "skipped":
        return [f"<h3>{name}</h3><p class='note'>skipped: {message}</p>"]
    bounds = stage.get("bounds", {})
    free = ", ".join(f"{p} in [{num(bounds[p][0])}, {num(bounds[p][1])}]" if p in bounds else p
                     for p in stage.get("free", []))
    out = [f"<h3>{name}</h3><p>{message}</p><p>free: {html.escape(free)}; matches: "
           f"{html.escape(', '.join(stage.get('targets', [])))}.</p>"]
    if not stage.get("evaluations"):
        return out + ["<p class='note'>no evaluations recorded</p>"]
    out.append(f"<img alt='path' src='{path_figure(stage)}'>")
    out += evaluations_table(stage)
    s = stage.get("sensitivity")
    if s:
        out.append(f"<p>Sensitivity at relative step {num(s.get('step'))}: d ln target / d ln "
                   "parameter.</p><table><tr><th></th>"
                   + "".join(f"<th>{html.escape(p)}</th>" for p in s["parameters"]) + "</tr>")
        lim = max((abs(x) for row in s["matrix"] for x in row), default=0) or 1
        for t, row in zip(s["targets"], s["matrix"]):  # shaded: red positive, blue negative
            out.append(f"<tr><td>{label(t, unit=False)}</td>" + "".join(
                f"<td style='background:rgba({'220,60,60' if x > 0 else '60,90,220'},"
                f"{0.5 * abs(x) / lim:.2f})'>{x:+.3f}</td>" for x in row) + "</tr>")
        out.append("</table>")
    return out


def curves_section(root, cal, notes):
    targets, achieved = cal.get("targets", {}), cal.get("achieved", {})
    runs, uris = cal.get("verification", {}), []
    for test in ("compression", "tension", "hydrostatic", "triaxial"):
        if test not in runs:
            continue
        sim = guarded(notes, f"{test} run", read_csv, os.path.join(root, runs[test], "curve.csv"))
        key = test + "_curve"
        target = guarded(notes, key, read_csv, targets[key]) if key in targets.keys() & COLUMNS else None
        if target is not None and not set(COLUMNS[key]) <= set(target):
            notes.append(f"{key}: {targets[key]} lacks columns {', '.join(COLUMNS[key])}")
            target = None
        if sim is None:
            continue
        if test in ("compression", "tension"):
            uris.append(guarded(notes, test, uniaxial_figure, sim, targets, test == "tension"))
        elif test == "hydrostatic":
            uris.append(guarded(notes, test, hydrostatic_figure, sim, target,
                                achieved.get("hydrostatic_rms")))
        else:
            uris.append(guarded(notes, test, triaxial_figure, sim, target, targets, achieved))
    return [f"<img alt='curve' src='{uri}'>" for uri in uris if uri]


def build(root, cal):
    sample, stages = cal.get("sample", {}), cal.get("stages", [])
    out = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>demcrete calibration</title>",
           "<style>body{font-family:sans-serif;margin:2em;max-width:1300px}"
           "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;"
           "padding:2px 8px;text-align:right}th{background:#eee}img{width:420px;margin:4px}"
           "img[alt=path],img[alt=curve]{width:auto;max-width:100%}"
           ".wide{overflow-x:auto}.best{background:#ffe9a8}.met{color:#070}.unmet{color:#b00}"
           ".free{font-weight:bold}.note{color:#666;font-style:italic}</style></head><body>",
           "<h1>demcrete calibration</h1>",
           f"<p>Configuration {html.escape(str(cal.get('config', '?')))}; sample "
           f"{html.escape(str(sample.get('file', '?')))}: {num(sample.get('n_particles'))} spheres, "
           f"{num(sample.get('n_links'))} links. A stage stops at relative error "
           f"{num(cal.get('tolerance'))}; met: within {num(cal.get('check_tolerance'))} "
           f"(hydrostatic RMS: within {num(cal.get('curve_tolerance'))}).</p>",
           "<h2>Targets and achieved</h2>"]
    out += targets_table(cal, cal.get("achieved", {}), cal.get("errors", {}), cal.get("met", {}))
    sources = cal.get("target_sources", {})
    if isinstance(sources, dict) and sources:
        out.append("<p>Targets from: " + "; ".join(
            f"{html.escape(str(k))}: {html.escape(str(v))}" for k, v in sorted(sources.items())) + ".</p>")
    free = {}
    for st in stages:
        for p in st.get("free", []):
            free.setdefault(p, []).append(str(st.get("name", "?")))
    start = cal.get("start_material", {})
    out.append("<h2>Parameters</h2><p>Bold: set free by a stage.</p><table><tr><th>key</th>"
               "<th>start</th><th>calibrated</th><th>ratio</th><th>free in</th></tr>")
    for k, v in cal.get("calibrated_material", {}).items():
        s = start.get(k)
        ratio = f"{v / s:.4g}" if is_num(v) and is_num(s) and s != 0 else ""
        out.append(f"<tr{' class=free' if k in free else ''}><td>{html.escape(k)}</td><td>{num(s)}"
                   f"</td><td>{num(v)}</td><td>{ratio}</td>"
                   f"<td>{html.escape(', '.join(free.get(k, [])))}</td></tr>")
    out.append("</table><h2>Curves at the calibrated material</h2>")
    notes = []
    out += curves_section(root, cal, notes) or ["<p class='note'>no verification curves</p>"]
    out += [f"<p class='note'>{html.escape(n)}</p>" for n in notes]
    out.append("<h2>Stages</h2>")
    for n, st in enumerate(stages):
        out += stage_section(st, n)
    check = cal.get("check")
    if check:
        out.append(f"<h2>Check on {num(check.get('n_particles'))} spheres</h2>")
        out += targets_table(cal, check.get("achieved", {}), check.get("errors", {}),
                             check.get("met", {}), beside=cal.get("achieved", {}))
    out.append(IMAGES_SCRIPT)
    out.append("</body></html>")
    return out


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    root = sys.argv[1]
    source = os.path.join(root, "calibration.json")
    try:
        with open(source) as f:
            cal = json.load(f)
    except (OSError, ValueError) as e:
        why = e.strerror if isinstance(e, OSError) else f"not JSON ({e})"
        sys.exit(f"calibration_report: {source}: {why}")
    if not isinstance(cal, dict):
        sys.exit(f"calibration_report: {source}: not a JSON object")
    try:
        out = build(root, cal)
    except (KeyError, TypeError, AttributeError, ValueError, IndexError) as e:
        sys.exit(f"calibration_report: {source}: malformed ({type(e).__name__}: {e})")
    write_atomically(os.path.join(root, "report.html"), out)


if __name__ == "__main__":
    main()
