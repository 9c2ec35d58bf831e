#!/usr/bin/python3
"""Write DIR/report.html for a `demcrete campaign` folder: the parameter table, each
test's results and plots, the sample's radius and link-orientation histograms, the
limit-state points of the triaxial tests in the (p, q)
plane, and, where a test names a reference curve (CSV, ../shared/reference/README.md
format), the experimental curve beside the simulated one. Self-contained: every image is
embedded. Every test's loading path shows in the (p, q) plane, and each test's stages in a
table (name, steps, what stopped it, p and q at its end): paths and presets alike. A test
that ended at max_steps (exit status 3) shows its results, marked as unfinished. A script
in the page records how many images loaded (body data-images-ok).
Usage: /usr/bin/python3 scripts/report.py DIR"""
import base64
import csv
import html
import io
import json
import os
import subprocess
import sys
import tomllib

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
TEST_PLOTS = ["stress_strain", "q_eps1", "p_ev", "states", "stress_path"]
IMPACT_PLOTS = ["projectile", "energy", "section", "states"]  # plot_run.py's for an impact run
MAX_STEPS = 3  # the exit status of a run whose stage ended at max_steps (results written)
RESULTS = [("young", "E [GPa]", 1e-9), ("poisson", "nu [-]", 1), ("sigma_c", "sigma_c [MPa]", 1e-6),
           ("sigma_t", "sigma_t [MPa]", 1e-6),
           ("splitting_strength", "splitting strength [MPa]", 1e-6), ("confinement", "p_c [MPa]", 1e-6),
           ("peak_q", "peak q [MPa]", 1e-6), ("eps1_at_peak", "eps1 at peak [%]", 100),
           ("transition_p", "transition p [MPa]", 1e-6), ("transition_q", "transition q [MPa]", 1e-6),
           ("p_reached", "p reached [MPa]", 1e-6), ("ev_at_p_reached", "ev there [%]", 100),
           ("inertial_number", "inertial number [-]", 1), ("steps", "steps", 1),
           ("wall_s", "wall [s]", 1)]


# the campaign's [[test]] roles, in the order the report shows them
ROLES = [("calibration", "calibration (the tests of the paper's calibration)"),
         ("prediction", "prediction (the calibrated parameters unchanged)"),
         ("", "tests")]


def embed(path):
    with open(path, "rb") as f:
        return "data:image/png;base64," + base64.b64encode(f.read()).decode()


def figure_uri(fig):
    buf = io.BytesIO()
    fig.tight_layout()
    fig.savefig(buf, format="png", dpi=100)
    plt.close(fig)
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode()


def read_csv(path):
    """The numeric columns of a CSV with a header line; lines starting with # are skipped,
    and so are text columns (a run's stage)."""
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].lstrip().startswith("#")]
    if len(rows) < 2:
        raise ValueError(f"{path}: no data")
    table = {}
    for i, name in enumerate(h.strip() for h in rows[0]):
        try:
            table[name] = np.array([float(r[i]) for r in rows[1:]])
        except (ValueError, IndexError):
            pass
    return table


def write_atomically(target, lines):
    """The lines to target through a temporary file: a failure leaves the old one."""
    with open(target + ".tmp", "w") as f:
        f.write("\n".join(lines))
    os.replace(target + ".tmp", target)


# counts the images that loaded into body data-images-ok (the tests read it headless)
IMAGES_SCRIPT = ("<script>window.addEventListener('load',function(){var i=document.images,n=0;"
                 "for(var k=0;k<i.length;k++)if(i[k].complete&&i[k].naturalWidth>0)n++;"
                 "document.body.setAttribute('data-images-ok',n+'/'+i.length);});</script>")


def reference_figure(name, folder, reference):
    sim, ref = read_csv(os.path.join(folder, "curve.csv")), read_csv(reference)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    if {"ev", "p"} <= set(ref):
        ax.plot([100 * v for v in sim["ev"]], [v / 1e6 for v in sim["p"]], label="simulated")
        ax.plot([100 * v for v in ref["ev"]], [v / 1e6 for v in ref["p"]], "k:", label="reference")
        ax.set(xlabel="ev [%]", ylabel="p [MPa]")
    elif {"eps1", "s1"} <= set(ref):
        ax.plot([100 * v for v in sim["eps1"]], [v / 1e6 for v in sim["s1"]], label="simulated eps1")
        ax.plot([100 * v for v in sim["eps2"]], [v / 1e6 for v in sim["s1"]], label="simulated eps2")
        ax.plot([100 * v for v in ref["eps1"]], [v / 1e6 for v in ref["s1"]], "k:",
                label="reference eps1")
        if "eps2" in ref:
            ax.plot([100 * v for v in ref["eps2"]], [v / 1e6 for v in ref["s1"]], "k-.",
                    label="reference eps2")
        ax.set(xlabel="strain [%]", ylabel="s1 [MPa]")
    else:
        raise SystemExit(f"{reference}: columns {sorted(ref)}; allowed: ev,p or eps1,eps2,s1,...")
    ax.set_title(f"{name}: simulated and reference")
    ax.legend(fontsize=7)
    fig.tight_layout()
    return figure_uri(fig)


def limit_state_figure(tests, root):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    shown = False
    # every test's loading path, faint, under the transitions
    for k, t in enumerate(tests):
        if "summary" not in t or "impact" in t["summary"]:  # a shot has no loading path
            continue
        curve = read_csv(os.path.join(root, t["folder"], "curve.csv"))
        ax.plot(curve["p"] / 1e6, curve["q"] / 1e6, color=f"C{k % 10}", lw=0.8, alpha=0.5,
                label=t["name"])
        shown = True
    for t in tests:
        s = t.get("summary", {})
        if "transition_p" not in s:
            continue
        found = s.get("transition_found", True)
        ax.plot([s["transition_p"] / 1e6], [s["transition_q"] / 1e6], "ko",
                mfc="k" if found else "none")
        ax.annotate(t["name"], (s["transition_p"] / 1e6, s["transition_q"] / 1e6), fontsize=7)
    if not shown:
        plt.close(fig)
        return None
    ax.axhline(0, color="gray", lw=0.5)
    ax.set(xlabel="p [MPa]", ylabel="q [MPa]",
           title="loading paths and contraction-dilatancy transitions (o; open: not reached)")
    ax.set_xlim(left=0)
    ax.legend(fontsize=6)
    fig.tight_layout()
    return figure_uri(fig)


def stage_steps(s, name):
    """The steps at which the stage `name` of a summary starts (the previous stage's end)
    and ends, or None."""
    start = 0
    for st in s.get("stages", []):
        end = st.get("end", {}).get("step", start)
        if st["name"] == name:
            return start, end
        start = end
    return None


def triaxial_figures(tests, root):
    """All triaxial tests overlaid, as the paper's figs. 15-16: q against the axial strain of
    the deviatoric stage (counted from its start), and p against ev over the whole test."""
    triaxial = [t for t in tests if t.get("summary", {}).get("protocol") == "triaxial"]
    if not triaxial:
        return []
    triaxial.sort(key=lambda t: t["summary"].get("confinement", 0))
    fig_q, ax_q = plt.subplots(figsize=(6, 4.5))
    fig_p, ax_p = plt.subplots(figsize=(6, 4.5))
    for k, t in enumerate(triaxial):
        s = t["summary"]
        curve = read_csv(os.path.join(root, t["folder"], "curve.csv"))
        label = f"{t['name']} ({s.get('confinement', 0) / 1e6:g} MPa)"
        span = stage_steps(s, "deviatoric") or (0, curve["step"][-1])
        rows = (curve["step"] >= span[0]) & (curve["step"] <= span[1])  # not the unloading
        eps1 = curve["eps1"][rows] - curve["eps1"][rows][0]
        ax_q.plot(100 * eps1, curve["q"][rows] / 1e6, color=f"C{k % 10}", label=label)
        ax_p.plot(100 * curve["ev"], curve["p"] / 1e6, color=f"C{k % 10}", label=label)
    ax_q.set(xlabel="eps1 from the deviatoric stage's start [%]", ylabel="q [MPa]",
             title="triaxial tests: deviatoric stress (paper fig. 15)")
    ax_p.set(xlabel="ev [%]", ylabel="p [MPa]",
             title="triaxial tests: mean stress and volume (paper fig. 16)")
    for ax in (ax_q, ax_p):
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    return [("triaxial q-eps1", figure_uri(fig_q)), ("triaxial p-ev", figure_uri(fig_p))]


def stages_table(s):
    rows = ["<table><tr><th>stage</th><th>steps</th><th>stopped by</th><th>p at its end [MPa]</th>"
            "<th>q [MPa]</th><th>eps1 [%]</th><th>ev [%]</th></tr>"]
    for k, st in enumerate(s.get("stages", [])):
        end = st.get("end", {})
        num = lambda key, scale: f"{end[key] * scale:.4g}" if key in end else ""  # noqa: E731
        rows.append(f"<tr><td>{k + 1} {html.escape(st['name'])}</td><td>{st['steps']}</td>"
                    f"<td>{html.escape(st['stopped_by'])}</td><td>{num('p', 1e-6)}</td>"
                    f"<td>{num('q', 1e-6)}</td><td>{num('eps1', 100)}</td><td>{num('ev', 100)}</td></tr>")
    rows.append("</table>")
    return rows


def cell(v, scale):
    if isinstance(v, bool) or v is None:
        return html.escape(str(v)) if v is not None else ""
    if isinstance(v, (int, float)):
        x = v * scale
        return f"{x:.4g}" if isinstance(v, float) else str(int(x))
    return html.escape(str(v))


def where(campaign):
    """How the runs ran: local processes, or Slurm jobs (campaign.json's launcher)."""
    if campaign.get("launcher") == "slurm":
        jobs = ", ".join(t["job"] for t in campaign["tests"] if t.get("job"))
        return f"Slurm jobs {html.escape(jobs)} ({campaign['jobs']} at most at a time)"
    return f"{campaign['jobs']} runs at a time"


def grown(tests):
    """The tests that got the cores of ended ones (campaign.json's threads_at_end)."""
    more = [f"{html.escape(t['name'])} on {t['threads_at_end']}" for t in tests if "threads_at_end" in t]
    return f"; as cores came free, these went on with more: {', '.join(more)}" if more else ""


def plots_of(summary):
    return IMPACT_PLOTS if "impact" in summary else TEST_PLOTS


def impact_section(tests, root):
    """the shots: a table of each, and the residual velocity against the striking velocity
    beside Hanchak et al.'s with the Recht-Ipson fits and the ballistic limits
    (scripts/ballistic.py; it also writes DIR/ballistic.json)"""
    if not any("impact" in t.get("summary", {}) for t in tests):
        return []
    done = subprocess.run([sys.executable, os.path.join(HERE, "ballistic.py"), root],
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:  # the rest of the report still comes out
        return ["<h2>Impact</h2><p class='failed'>scripts/ballistic.py failed: "
                f"{html.escape(done.stderr.strip().splitlines()[-1] if done.stderr.strip() else '?')}</p>"]
    result = json.load(open(os.path.join(root, "ballistic.json")))
    out = ["<h2>Impact</h2><table><tr><th>shot</th><th>Vs [m/s]</th><th>Vr [m/s]</th>"
           "<th>Hanchak Vr [m/s]</th><th>within 10 % or 40 m/s</th><th>penetration [mm]</th>"
           "<th>entry crater [mm]</th><th>exit crater [mm]</th><th>broken links</th>"
           "<th>energy balance</th><th>steps</th><th>wall [s]</th></tr>"]
    summaries = {t["name"]: t["summary"] for t in tests if "impact" in t.get("summary", {})}
    for shot in result["shots"]:
        s = summaries[shot["name"]]
        i = s["impact"]
        data = shot["data_residual_velocity"]
        ok = {None: "-", True: "yes", False: "<span class='failed'>no</span>"}[shot["within_tolerance"]]
        vr = {"through": f"{shot['residual_velocity']:.0f}", "stopped": "0 (stopped)",
              "unfinished": "<span class='failed'>unfinished</span>"}[shot["outcome"]]
        out.append(f"<tr><td>{html.escape(shot['name'])}</td><td>{shot['striking_velocity']:.0f}</td>"
                   f"<td>{vr}</td><td>{'-' if data is None else data}</td><td>{ok}</td>"
                   f"<td>{1e3 * i['penetration_depth']:.0f}</td>"
                   f"<td>{1e3 * i['entry_crater']['diameter']:.0f}</td>"
                   f"<td>{1e3 * i['exit_crater']['diameter']:.0f}</td>"
                   f"<td>{i['broken_links_by_depth']['total']}</td>"
                   f"<td>{s['energy']['relative_error_highest']:.1e}</td><td>{s['steps']}</td>"
                   f"<td>{s['wall_s']:.0f}</td></tr>")
    out.append("</table>")
    df, f = result["data_fit"], result["fit"]
    out.append(f"<p>Recht-Ipson fits, Vr = a (Vs^p - Vbl^p)^(1/p): the test data's gives a "
               f"ballistic limit of {df['vbl']:.0f} m/s (p {df['p']:.2f}, a {df['a']:.2f}, rms "
               f"{df['rms']:.1f} m/s)")
    if f:
        out.append(f"; ours {f['vbl']:.0f} m/s, {100 * f['vbl_error']:+.1f} % from it (p "
                   f"{f['p']:.2f}, a {f['a']:.2f}, rms {f['rms']:.1f} m/s"
                   f"{'; ' + f['held'] if f['held'] else ''})")
    lo, hi = result["bracket"]
    if lo is not None or hi is not None:
        out.append(f". Our shots put it above {'-' if lo is None else f'{lo:.0f}'} m/s (the fastest "
                   f"that stopped) and below {'-' if hi is None else f'{hi:.0f}'} m/s (the slowest through)"
                   f"{'' if result['bracket_ordered'] else ': out of order, a faster shot stopped'}")
    out.append(".</p>")
    out.append(f"<img alt='ballistic' src='{embed(os.path.join(root, 'plots', 'ballistic.png'))}'>")
    return out


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    root = sys.argv[1]
    campaign = json.load(open(os.path.join(root, "campaign.json")))
    tests = campaign["tests"]
    material = {}
    for t in tests:
        folder = os.path.join(root, t["folder"])
        # a failed test shows no results: its folder may hold an earlier run's
        if t["status"] in (0, MAX_STEPS) and os.path.exists(os.path.join(folder, "summary.json")):
            t["summary"] = json.load(open(os.path.join(folder, "summary.json")))
            plots = [os.path.join(folder, "plots", p + ".png") for p in plots_of(t["summary"])]
            if not all(os.path.exists(p) for p in plots):
                subprocess.run([sys.executable, os.path.join(HERE, "plot_run.py"), folder],
                               check=True, stdout=subprocess.DEVNULL)
            # the campaign's parameters: those of its first test that takes them
            if not material and "material_file" not in t:
                with open(os.path.join(folder, "config.resolved.toml"), "rb") as f:
                    resolved = tomllib.load(f)
                material = resolved["material"]
    out = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>demcrete campaign</title>",
           "<style>body{font-family:sans-serif;margin:2em;max-width:1300px}"
           "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;"
           "padding:2px 8px;text-align:right}th{background:#eee}img{width:420px;margin:4px}"
           ".results{overflow-x:auto}.results table{font-size:12px}"
           ".results td,.results th{padding:2px 4px}.results th{max-width:6em}"
           ".failed{color:#b00}</style></head><body>",
           "<h1>demcrete campaign</h1>",
           f"<p>{html.escape(campaign['campaign'])}; sample {html.escape(campaign['sample'])}; "
           f"{where(campaign)}, {campaign['threads_per_run']} thread(s) each{grown(tests)}.</p>",
           "<h2>Local parameters</h2>"]
    if campaign.get("material_file"):
        out.append(f"<p>From {html.escape(campaign['material_file'])} (a demcrete calibrate "
                   "result); the prediction tests were not part of its calibration.</p>")
    if material:
        out.append("<table><tr><th>key</th><th>value</th></tr>")
        for k, v in material.items():
            out.append(f"<tr><td>{html.escape(k)}</td><td>{html.escape(str(v))}</td></tr>")
        out.append("</table>")
    own = [t for t in tests if "material_file" in t or "sample" in t or t.get("own_specimen")]
    if own:
        out.append("<p>Tests with a specimen of their own (their config.resolved.toml holds "
                   "their parameters):</p><ul>")
        for t in own:
            parts = [f"material {t['material_file'] or 'its own table'}"
                     if "material_file" in t else "",
                     f"sample {t['sample']}" if "sample" in t else "",
                     "its own [specimen]" if t.get("own_specimen") else ""]
            out.append(f"<li>{html.escape(t['name'])}: "
                       f"{html.escape(', '.join(p for p in parts if p))}</li>")
        out.append("</ul>")
    groups = [(title, [t for t in tests if t.get("role", "") == role]) for role, title in ROLES]
    groups = [(title, members) for title, members in groups if members]
    for title, members in groups:
        out.append(f"<h2>Results: {html.escape(title)}</h2><div class='results'><table><tr>"
                   "<th>test</th><th>protocol</th><th>status</th>")
        out += [f"<th>{html.escape(label)}</th>" for _, label, _ in RESULTS]
        out.append("</tr>")
        for t in members:
            s = t.get("summary", {})
            why = t.get("job_state", t["status"])
            status = ("ok" if t["status"] == 0 else
                      "<span class='failed'>unfinished (max_steps)</span>" if t["status"] == MAX_STEPS
                      else f"<span class='failed'>failed ({why})</span>")
            out.append(f"<tr><td>{html.escape(t['name'])}</td><td>{html.escape(s.get('protocol', ''))}"
                       f"</td><td>{status}</td>")
            out += [f"<td>{cell(s.get(key), scale)}</td>" for key, _, scale in RESULTS]
            out.append("</tr>")
        out.append("</table></div>")
    sample_json = os.path.join(root, "sample.json")
    if os.path.exists(sample_json):
        sample = json.load(open(sample_json))
        subprocess.run([sys.executable, os.path.join(HERE, "plot_sample.py"), sample_json,
                        os.path.join(root, "sample.png")], check=True, stdout=subprocess.DEVNULL)
        out.append(f"<h2>Sample</h2><p>{sample['n_particles']} spheres, compacity "
                   f"{sample['compacity']:.4f}, gamma {sample['interaction_range']:.4f} for "
                   f"{sample['mean_links']:.2f} links per sphere, isotropy "
                   f"{sample['isotropy']:.4f} (0: isotropic).</p>")
        out.append(f"<img alt='sample' src='{embed(os.path.join(root, 'sample.png'))}'>")
    limit = limit_state_figure(tests, root)
    if limit:
        out.append(f"<h2>Limit states and loading paths</h2><img alt='limit states' src='{limit}'>")
    out += impact_section(tests, root)
    overlays = triaxial_figures(tests, root)
    if overlays:
        out.append("<h2>Triaxial tests together</h2>")
        out += [f"<img alt='{alt}' src='{uri}'>" for alt, uri in overlays]
    for t in [t for _, members in groups for t in members]:
        out.append(f"<h2>{html.escape(t['name'])} ({html.escape(t.get('role') or 'test')})</h2>")
        if "summary" not in t:
            out.append(f"<p class='failed'>No results: see {html.escape(t['folder'])}/run.log.</p>")
            continue
        folder = os.path.join(root, t["folder"])
        out += stages_table(t["summary"])
        for plot in plots_of(t["summary"]):
            out.append(f"<img alt='{plot}' src='{embed(os.path.join(folder, 'plots', plot + '.png'))}'>")
        # the splitting test's crack pattern (scripts/crack_pattern.py)
        cracks = os.path.join(folder, "plots", "crack_pattern.png")
        if os.path.exists(cracks):
            out.append(f"<img alt='crack_pattern' src='{embed(cracks)}'>")
        if t.get("reference"):
            uri = reference_figure(t["name"], folder, t["reference"])
            out.append(f"<img alt='reference' src='{uri}'>")
    out.append(IMAGES_SCRIPT)
    out.append("</body></html>")
    write_atomically(os.path.join(root, "report.html"), out)


if __name__ == "__main__":
    main()
