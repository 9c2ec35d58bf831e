#!/usr/bin/python3
"""The numbers that compare a finished `demcrete campaign` with the paper's findings
(figs. 13-23): hydrostatic tangent bulk slope, linear-law straightness, tensile
interactions and broken links against the confinement, the 100 MPa plateau, the
contraction-dilatancy transitions in the (p, q) plane, the fabric of the
compression-hardening interactions and the non-affine displacement field at the highest
confinement, the peaks, the links broken in uniaxial compression.

Usage:
    /usr/bin/python3 scripts/paper_findings.py CAMPAIGN_DIR [--run NAME=RUN_DIR ...] [--window N]

CAMPAIGN_DIR holds campaign.json and a folder per test (summary.json, curve.csv,
snapshots/). Each --run adds a `demcrete run` folder under NAME: `linear_hydrostatic` is
the linear-law run of finding 2, `triaxial_650_unload` a triaxial test with unload = true
(finding 11: the links its unloading breaks), triaxial runs (triaxial_5kPa=...) join the confinement
tables. --window: the tangents' half-window in rows (default: a 40th of the rows).
Prints a summary, writes CAMPAIGN_DIR/findings.json (atomically) and PNG figures in
CAMPAIGN_DIR/findings/. A finding whose tests are missing is skipped with a message
({"skipped": ...} in the JSON). SI units, compression positive, y the loading axis.
"""
import argparse
import json
import math
import os
import sys
import tempfile

import numpy as np

from campaign_data import (ACTIVE, BROKEN, HARDENING, MPA, Skip, at_confinement,
                           line_fit, load_run, loading_stage, peak_row, read_vtp, snapshot,
                           stage_rows, table, tangent, with_start)

# ---------------------------------------------------------------- the findings
# Each takes the tests t (t.every, t.triaxial and t.loaded sorted by confinement,
# t.linear, t.window) and returns its JSON entry; `_` keys only feed the figures.

def hydrostatic(t):
    """1. The tangent bulk slope dp/dev along the loading; links broken by the loading
    and by the unloading."""
    run = next((r for r in t.every if r["protocol"] == "hydrostatic"), None)
    if run is None:
        raise Skip("no hydrostatic test")
    c, rows = run["curve"], with_start(run, True)
    p, ev = c["p"][rows], c["ev"][rows]
    top, w = p[-1], t.window or max(1, len(p) // 40)
    k = tangent(ev, p, w)
    first = (p >= 0.02 * top) & (p <= 0.08 * top)  # the initial slope, past the bedding toe
    initial = line_fit(ev[first], p[first])[1] if first.sum() >= 2 else float(k[1])
    after = np.flatnonzero((p > 0.08 * top) & (p <= 0.9 * top))
    soft = after[k[after] < 0.9 * initial]  # compaction: 10 % under the initial slope
    if soft.size == 0:
        raise Skip(f"{run['name']}: the slope never falls 10 % under its initial value")
    low = soft[0] + int(np.nanargmin(k[soft[0]:after[-1] + 1]))
    last = p >= 0.9 * top
    top_slope = line_fit(ev[last], p[last])[1] if last.sum() >= 2 else float(k[-1])
    loading, start = stage_rows(run)
    b0, b1 = c["n_broken"][start], c["n_broken"][loading[-1]]
    out = {"test": run["name"], "window_rows": w, "initial_slope": initial,
           "compaction_onset_p": p[soft[0]], "min_slope": k[low], "min_slope_p": p[low],
           "min_slope_ev": ev[low], "top_slope": top_slope, "top_over_min": top_slope / k[low],
           "rises_again": bool(top_slope > 1.05 * k[low]), "p_max": top, "ev_at_p_max": ev[-1],
           "ev_at_p_reached": run["summary"].get("ev_at_p_reached"),
           "broken_end_loading": b1, "broken_by_loading": b1 - b0, "_curve": (p, k)}
    if "unloading" in set(c["stage"]):
        b2 = c["n_broken"][stage_rows(run, "unloading")[0][-1]]
        out.update(broken_end_unloading=b2, broken_by_unloading=b2 - b1)
    return out


def linear_hydrostatic(t):
    """2. Straightness of p(ev) over 10-90 % of p_max for the linear law."""
    if t.linear is None:
        raise Skip("no --run linear_hydrostatic=DIR")
    rows = with_start(t.linear, True)
    p, ev = t.linear["curve"]["p"][rows], t.linear["curve"]["ev"][rows]
    k = tangent(ev, p, t.window or max(1, len(p) // 40))
    mid = (p >= 0.1 * p[-1]) & (p <= 0.9 * p[-1])
    if mid.sum() < 3:
        raise Skip(f"{t.linear['name']}: fewer than 3 rows within 10-90 % of p_max")
    _, b, r2 = line_fit(ev[mid], p[mid])
    lo, hi = np.nanmin(k[mid]), np.nanmax(k[mid])
    return {"test": t.linear["name"], "p_max": p[-1], "slope": b, "r2": r2, "tangent_min": lo,
            "tangent_max": hi, "tangent_max_over_min": hi / lo, "_curve": (p, k)}


def tension_vs_confinement(t):
    """3. Tensile interactions at the peak of q (and their share of the active ones:
    intact links and touching contacts), their largest count in the stage."""
    def row(run):
        c = run["curve"]
        rows, _, pk = peak_row(run)
        active = sum(c[k][pk] for k in ACTIVE)
        most = rows[int(np.argmax(c["n_tension"][rows]))]
        return {"n_tension_at_peak": c["n_tension"][pk], "n_active_at_peak": active,
                "tension_share_at_peak": c["n_tension"][pk] / active,
                "hardening_share_at_peak": c["n_compression_hardening"][pk] / active,
                "n_tension_max": c["n_tension"][most], "eps1_at_tension_max": c["eps1"][most]}
    return {"rows": table(t.loaded, row, "triaxial or uniaxial compression")}


def broken_vs_confinement(t):
    """4. Broken links at the deviatoric stage's end and at its peak; do those at the end
    level off above 100 MPa (relative change 100 MPa -> highest against 50 -> 100 MPa)?"""
    def row(run):
        c = run["curve"]
        rows, start, pk = peak_row(run)
        return {"n_broken_end": c["n_broken"][rows[-1]], "n_broken_at_peak": c["n_broken"][pk],
                "broken_in_deviatoric": c["n_broken"][rows[-1]] - c["n_broken"][start]}
    out = {"rows": table(t.triaxial, row, "triaxial")}
    by = {r["test"]: r for r in out["rows"]}
    t50, t100 = at_confinement(t.triaxial, 50 * MPA), at_confinement(t.triaxial, 100 * MPA)
    high = t.triaxial[-1]
    if not (t50 and t100 and high["confinement"] > 1.5 * t100["confinement"]) or \
            not all(r["name"] in by for r in (t50, t100, high)):
        out["level_off"] = {"skipped": "needs triaxial tests at 50, 100 MPa and a higher one"}
        return out
    v50, v100, vh = (by[r["name"]]["n_broken_end"] for r in (t50, t100, high))
    low, hi = (v100 - v50) / v50 if v50 else math.nan, (vh - v100) / v100 if v100 else math.nan
    out["level_off"] = {"high_test": high["name"], "change_50_to_100": low,
                        "change_100_to_high": hi, "levels_off": bool(abs(hi) < abs(low))}
    return out


def plateau(t):
    """5. Flatness of q over the last 40 % of the deviatoric strain: (max-min)/mean and
    the slope against the initial one (the first 10 %, at most 0.2 % of strain); every
    test, and the 100 MPa one."""
    def row(run):
        rows = with_start(run)
        de = run["curve"]["eps1"][rows] - run["curve"]["eps1"][rows[0]]
        q = run["curve"]["q"][rows]
        first, last = de <= min(0.1 * de[-1], 0.002), de >= 0.6 * de[-1]
        if first.sum() < 3:
            first = np.arange(len(de)) < 3
        if last.sum() < 2:
            raise Skip("too few rows for the plateau")
        initial, late = line_fit(de[first], q[first])[1], line_fit(de[last], q[last])[1]
        return {"strain_range": de[-1], "q_rel_change_last40": np.ptp(q[last]) / q[last].mean(),
                "slope_last40": late, "slope_initial": initial,
                "slope_ratio_last40": late / initial}
    rows, t100 = table(t.triaxial, row, "triaxial"), at_confinement(t.triaxial, 100 * MPA)
    at100 = [r for r in rows if t100 and r["test"] == t100["name"]]
    return {"rows": rows, "at_100mpa": at100[0] if at100 else {"skipped": "no 100 MPa test"}}


def transitions(t):
    """6. Contraction-dilatancy transitions (eps1 from the stage's start) and the line
    q = a + b p through those found."""
    def row(run):
        s, e0 = run["summary"], run["curve"]["eps1"][stage_rows(run)[1]]
        te = s.get("transition_eps1")
        return {"transition_p": s.get("transition_p"), "transition_q": s.get("transition_q"),
                "transition_found": bool(s.get("transition_found", False)),
                "transition_eps1_from_stage": None if te is None else te - e0}
    rows = table(t.triaxial, row, "triaxial")
    found = [r for r in rows if r["transition_found"] and r["transition_p"] is not None]
    try:
        a, b, r2 = line_fit([r["transition_p"] for r in found], [r["transition_q"] for r in found])
        fit = {"a": a, "b": b, "r2": r2, "n": len(found)}
    except Skip as e:
        fit = {"skipped": f"{e} (transitions found: {len(found)})"}
    return {"rows": rows, "line_fit": fit}


def fabric(n, w):
    f = np.einsum("i,ij,ik->jk", w, n, n) / w.sum()
    return {"tensor": f, "eigenvalues": np.linalg.eigvalsh(f), "cos2_y": f[1, 1]}


def fabric_highest_confinement(t):
    """7. Fabric of the compression-hardening interactions (and of all active ones) at
    the deviatoric stage's end of the highest confinement; cos2_y 1/3: isotropic."""
    if not t.triaxial:
        raise Skip("no triaxial test")
    run = t.triaxial[-1]
    path = snapshot(run, "interactions", loading_stage(run))
    v = read_vtp(path)
    d = v["points"][v["lines"][:, 1]] - v["points"][v["lines"][:, 0]]
    length = np.linalg.norm(d, axis=1)
    ok = length > 0
    n, state, fn = d[ok] / length[ok, None], v["state"][ok], np.abs(v["normal_force"][ok])
    hard, active = state == HARDENING, state < BROKEN
    if not hard.any():
        raise Skip(f"{run['name']}: no compression-hardening interaction in {path}")
    out = {"test": run["name"], "confinement": run["confinement"],
           "snapshot": os.path.relpath(path, run["folder"]),
           "n_hardening": int(hard.sum()), "n_active": int(active.sum()),
           "_angles": (np.degrees(np.arccos(np.clip(np.abs(n[hard, 1]), 0, 1))), fn[hard])}
    for label, m in (("hardening", hard), ("all_active", active)):
        out[label] = {"by_count": fabric(n[m], np.ones(m.sum())), "by_force": fabric(n[m], fn[m])}
    return out


def nonaffine_displacement(t):
    """8. The deviatoric stage's displacement increment less its affine fit, in the
    central z slice at the highest confinement; ux_over_uy < 1 and an angle near 90:
    mostly vertical, > 1 and near 0: horizontal."""
    if not t.triaxial:
        raise Skip("no triaxial test")
    run = t.triaxial[-1]
    if "hydrostatic" not in set(run["curve"]["stage"]):
        raise Skip(f"{run['name']}: no hydrostatic stage")
    return nonaffine(run, "hydrostatic", loading_stage(run))


def nonaffine(run, first, last):
    """The displacement increment from the end of stage `first` to the end of `last`, less
    its affine fit, in the central z slice (finding 8 and 11)."""
    before = read_vtp(snapshot(run, "spheres", first))
    after = read_vtp(snapshot(run, "spheres", last))
    common, jb, ja = np.intersect1d(before["sample_index"], after["sample_index"],
                                    return_indices=True)
    x, radius = before["points"][jb], before["radius"][jb]
    du = after["displacement"][ja] - before["displacement"][jb]
    basis = np.column_stack([x, np.ones(len(x))])
    coef = np.linalg.lstsq(basis, du, rcond=None)[0]  # du = G x + c over every sphere
    na = du - basis @ coef
    inside = np.abs(x[:, 2] - 0.5 * (x[:, 2].min() + x[:, 2].max())) < radius.max()
    u = na[inside][:, :2]
    vals, vecs = np.linalg.eigh(u.T @ u / len(u))
    ux, uy = np.abs(u[:, 0]).mean(), np.abs(u[:, 1]).mean()
    return {"test": run["name"], "confinement": run["confinement"], "n_spheres": len(common),
            "n_slice": int(inside.sum()), "affine_gradient": coef[:3].T,
            "mean_abs_ux": ux, "mean_abs_uy": uy, "ux_over_uy": ux / uy,
            "dominant_angle_from_x_deg": np.degrees(np.arctan2(abs(vecs[1, 1]), abs(vecs[0, 1]))),
            "orientation_anisotropy": (vals[1] - vals[0]) / (vals[1] + vals[0]),
            "nonaffine_over_total_rms": np.sqrt((na ** 2).sum() / (du ** 2).sum()),
            "_field": (x[inside], u)}


def unloading_cracks(t):
    """11. (--run triaxial_650_unload=DIR) The links intact at the deviatoric stage's end
    and broken or gone at the end of the unloading: their direction against the axis
    (<cos^2> 1/3: isotropic, 1: along it) beside that of every intact link; and the
    non-affine displacement increment of the unloading in the central slice."""
    run = t.unload
    if run is None:
        raise Skip("no --run triaxial_650_unload=DIR")
    stages = list(dict.fromkeys(run["curve"]["stage"]))
    deviatoric, last = loading_stage(run), stages[-1]
    if last == deviatoric:
        raise Skip(f"{run['name']}: no unloading stage")

    def intact(stage):
        v = read_vtp(snapshot(run, "interactions", stage))
        index = read_vtp(snapshot(run, "spheres", stage))["sample_index"].astype(np.int64)
        keep = (v["link"] == 1) & (v["state"] < BROKEN)
        a, b = index[v["lines"][keep, 0]], index[v["lines"][keep, 1]]
        d = v["points"][v["lines"][keep, 1]] - v["points"][v["lines"][keep, 0]]
        key = np.minimum(a, b) * (1 << 32) + np.maximum(a, b)  # the same in every snapshot
        return key, (d[:, 1] / np.linalg.norm(d, axis=1)) ** 2

    # each unloading stage apart (the axial stress back to the confinement first, then all)
    steps = []
    later = stages[stages.index(deviatoric):]
    for first, then in zip(later, later[1:]):
        before, cos2 = intact(first)
        broke = ~np.isin(before, intact(then)[0])
        near = cos2 >= np.cos(np.radians(30)) ** 2  # within 30 degrees of the axis
        steps.append({"from": first, "to": then, "n_intact_before": int(before.size),
                      "n_broken": int(broke.sum()),
                      "cos2_y_broken": float(cos2[broke].mean()) if broke.any() else None,
                      "cos2_y_intact": float(cos2.mean()),
                      "share_near_axis_broken": float(near[broke].mean()) if broke.any() else None,
                      "share_near_axis_intact": float(near.mean())})
    field = nonaffine(run, deviatoric, last)
    return {"test": run["name"], "confinement": run["confinement"], "stages": steps,
            "n_broken_by_unloading": sum(s["n_broken"] for s in steps),
            "nonaffine": {k: v for k, v in field.items() if k not in ("test", "confinement")}}


def peaks(t):
    """9. The peak of q, its eps1 absolute and from the loading stage's start."""
    def row(run):
        s, e0 = run["summary"], run["curve"]["eps1"][stage_rows(run)[1]]
        e = s.get("eps1_at_peak")
        return {"peak_q": s.get("peak_q", s.get("sigma_c")), "eps1_at_peak": e,
                "eps1_at_peak_from_stage": None if e is None else e - e0,
                "peak_found": s.get("peak_found")}
    return {"rows": table(t.loaded, row, "triaxial or uniaxial compression")}


def uniaxial_broken(t):
    """10. The share of links broken at the peak row of uniaxial compression, and at the end."""
    run = next((r for r in t.every if r["protocol"] == "uniaxial-compression"), None)
    if run is None:
        raise Skip("no uniaxial compression test")
    c, links = run["curve"], float(run["summary"]["n_links"])
    pk = peak_row(run)[2]
    return {"test": run["name"], "n_links": links, "eps1_at_peak_row": c["eps1"][pk],
            "n_broken_at_peak": c["n_broken"][pk], "broken_share_at_peak": c["n_broken"][pk] / links,
            "n_broken_end": c["n_broken"][-1], "broken_share_end": c["n_broken"][-1] / links}


FINDINGS = [hydrostatic, linear_hydrostatic, tension_vs_confinement, broken_vs_confinement,
            plateau, transitions, fabric_highest_confinement, nonaffine_displacement, peaks,
            uniaxial_broken, unloading_cracks]


# ---------------------------------------------------------------- figures

def figures(f, outdir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    made = []

    def save(fig, name):
        os.makedirs(outdir, exist_ok=True)
        fig.tight_layout()
        fig.savefig(os.path.join(outdir, name), dpi=120)
        plt.close(fig)
        made.append(name)

    curves = [(k, f[k]) for k in ("hydrostatic", "linear_hydrostatic") if "_curve" in f[k]]
    if curves:
        fig, ax = plt.subplots(figsize=(6, 4))
        for label, h in curves:
            ax.plot(h["_curve"][0] / MPA, h["_curve"][1] / 1e9, label=label)
            if "min_slope" in h:
                ax.plot(h["min_slope_p"] / MPA, h["min_slope"] / 1e9, "kv", label="minimum")
        ax.set(xlabel="p [MPa]", ylabel="tangent dp/dev [GPa]", title="hydrostatic loading")
        ax.legend()
        save(fig, "hydrostatic_slope.png")
    rows = [t for t in f["transitions"].get("rows", []) if t["transition_p"] is not None]
    if rows:
        fig, ax = plt.subplots(figsize=(5, 4))
        for t in rows:
            xy = (t["transition_p"] / MPA, t["transition_q"] / MPA)
            ax.plot(*xy, "o" if t["transition_found"] else "x", color="C0")
            ax.annotate(t["test"], xy, fontsize=8)
        fit = f["transitions"]["line_fit"]
        if "b" in fit:
            pp = np.array(ax.get_xlim())
            ax.plot(pp, fit["a"] / MPA + fit["b"] * pp, "k--", label=f"q = {fit['a'] / MPA:.1f}"
                    f" MPa + {fit['b']:.3f} p, R2 {fit['r2']:.3f}")
            ax.legend(fontsize=8)
        ax.set(xlabel="p [MPa]", ylabel="q [MPa]",
               title="contraction-dilatancy transitions (x: not found)")
        save(fig, "transitions_pq.png")
    if "_angles" in f["fabric_highest_confinement"]:
        theta, fn = f["fabric_highest_confinement"]["_angles"]
        edges = np.linspace(0, 90, 10)
        iso = np.cos(np.radians(edges[:-1])) - np.cos(np.radians(edges[1:]))
        fig, axes = plt.subplots(1, 2, subplot_kw={"projection": "polar"}, figsize=(9, 4.5))
        for ax, w, label in ((axes[0], None, "by count"), (axes[1], fn, "by |normal force|")):
            h = np.histogram(theta, edges, weights=w)[0]
            r = h / h.sum() / iso  # 1: isotropic
            for lo in (edges[:-1], 180 - edges[1:], 180 + edges[:-1], 360 - edges[1:]):
                ax.bar(np.radians(lo), r, width=np.radians(10), align="edge", alpha=0.7,
                       color="C1", edgecolor="k")
            ax.plot(np.linspace(0, 2 * np.pi, 200), np.ones(200), "k--", lw=0.8)
            ax.set_theta_zero_location("N")  # the y (loading) axis up
            ax.set_title(f"hardening: angle to y, {label}\n(over isotropic)", fontsize=9)
        save(fig, "fabric_rose.png")
    if "_field" in f["nonaffine_displacement"]:
        x, u = f["nonaffine_displacement"]["_field"]
        fig, ax = plt.subplots(figsize=(4.5, 8))
        ax.quiver(x[:, 0] * 1e3, x[:, 1] * 1e3, u[:, 0], u[:, 1], np.hypot(u[:, 0], u[:, 1]))
        ax.set(xlabel="x [mm]", ylabel="y [mm]", aspect="equal",
               title=f"non-affine increment, {f['nonaffine_displacement']['test']}")
        save(fig, "nonaffine_displacement.png")
    return made


# ---------------------------------------------------------------- output

def clean(value):
    """JSON-ready: numpy to Python, non-finite to None, private `_` keys dropped."""
    if isinstance(value, dict):
        return {k: clean(v) for k, v in value.items() if not k.startswith("_")}
    if isinstance(value, (list, tuple)):
        return [clean(v) for v in value]
    if isinstance(value, np.ndarray):
        return clean(value.tolist())
    if isinstance(value, np.generic):
        value = value.item()
    return None if isinstance(value, float) and not math.isfinite(value) else value


def write_json(path, data):
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(path) or ".", prefix=".findings.")
    try:
        with os.fdopen(fd, "w") as f:
            json.dump(clean(data), f, indent=2)
            f.write("\n")
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def fmt(v):
    if isinstance(v, float):
        return f"{v:.4g}"
    return "[" + ", ".join(map(fmt, v)) + "]" if isinstance(v, list) else str(v)


def show(name, value, indent="  "):
    """Print a finding: nested dicts indented, a list of rows one line each."""
    if isinstance(value, dict):
        print(f"{indent}{name}:")
        for k, v in value.items():
            show(k, v, indent + "  ")
    elif isinstance(value, list) and value and isinstance(value[0], dict):
        print(f"{indent}{name}:")
        for row in value:
            print(f"{indent}  - " + ", ".join(f"{k}={fmt(v)}" for k, v in row.items()))
    else:
        print(f"{indent}{name}: {fmt(value)}")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("campaign_dir")
    parser.add_argument("--run", action="append", default=[], metavar="NAME=RUN_DIR")
    parser.add_argument("--window", type=int, default=0, help="tangent half-window [rows]")
    args = parser.parse_args(argv)
    top = args.campaign_dir
    try:
        with open(os.path.join(top, "campaign.json")) as f:
            listed = json.load(f).get("tests", [])
    except (OSError, ValueError) as e:
        listed = print(f"no readable campaign.json in {top}: {e}") or []
    runs = {t.get("name", "?"): load_run(t.get("name", "?"), os.path.join(
        top, t.get("folder") or t.get("name", "")), t.get("status", "?")) for t in listed}
    for spec in args.run:
        name, sep, folder = spec.partition("=")
        if not sep:
            parser.error(f"--run {spec}: expected NAME=RUN_DIR")
        runs[name] = load_run(name, folder, "extra")
    linear = runs.pop("linear_hydrostatic", None)
    unload = runs.pop("triaxial_650_unload", None)
    every = sorted((r for r in runs.values() if r), key=lambda r: r["confinement"])
    t = argparse.Namespace(every=every, linear=linear, unload=unload, window=args.window,
                           triaxial=[r for r in every if r["protocol"] == "triaxial"],
                           loaded=[r for r in every if r["protocol"] in
                                   ("triaxial", "uniaxial-compression")])
    findings = {"campaign_dir": os.path.abspath(top),
                "tests": [{k: r[k] for k in ("name", "protocol", "status", "confinement")}
                          for r in every + [linear, unload] if r]}
    print(f"paper findings for {top} (SI units: Pa, strains as fractions)")
    for finding in FINDINGS:
        try:
            findings[finding.__name__] = finding(t)
        except (Skip, KeyError, ValueError, IndexError, OSError, ZeroDivisionError) as e:
            message = str(e) if isinstance(e, Skip) else f"{type(e).__name__}: {e}"
            findings[finding.__name__] = {"skipped": message}
        show(finding.__name__, clean(findings[finding.__name__]))
    try:
        findings["figures"] = figures(findings, os.path.join(top, "findings"))
    except (ImportError, OSError, ValueError, KeyError) as e:
        findings["figures"] = print(f"figures skipped: {e}") or []
    write_json(os.path.join(top, "findings.json"), findings)
    print(f"wrote {os.path.join(top, 'findings.json')} and {len(findings['figures'])} figures "
          f"in {os.path.join(top, 'findings')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
