"""scripts/paper_findings.py on a synthetic campaign folder with hand-known answers: a
hydrostatic curve whose tangent slope drops from 10 to 4 GPa at 200 MPa and rises to
12 GPa, triaxial tests whose q plateaus with a known slope, transitions on a known line,
broken links that level off, a uniaxial test with a known broken share; no snapshots
(those findings must be skipped, not crash) and one listed test whose folder is missing.
Run: /usr/bin/python3 -m pytest -q tests/regression/paper_findings_test.py"""
import csv
import json
import pathlib
import subprocess
import sys

import numpy as np
import pytest

SCRIPT = pathlib.Path(__file__).resolve().parents[2] / "scripts" / "paper_findings.py"
COLUMNS = ("step,time,stage,eps1,eps2,eps3,ev,ev_sum,s1,s2,s3,p,q,eps1_in,eps2_in,eps3_in,"
           "ev_in,n_tension,n_softening,n_compression_linear,n_compression_hardening,"
           "n_contact,n_none,n_broken,unbalanced,rate_factor").split(",")
MPA = 1e6


def write_test(top, name, summary, rows):
    folder = top / name
    folder.mkdir()
    (folder / "summary.json").write_text(json.dumps(summary))
    with open(folder / "curve.csv", "w", newline="") as f:
        w = csv.DictWriter(f, COLUMNS)
        w.writeheader()
        for i, r in enumerate(rows):
            w.writerow({**{k: 0 for k in COLUMNS}, "step": 100 * i, "n_compression_linear": 100,
                        **r})


def hydrostatic_rows():
    """p 0..650 MPa; K(p) 10 GPa to 100 MPa, down to 4 GPa at 200, up to 12 at 650."""
    p = np.linspace(0, 650 * MPA, 261)
    k = np.interp(p, [0, 100 * MPA, 200 * MPA, 650 * MPA], [10e9, 10e9, 4e9, 12e9])
    ev = np.concatenate([[0], np.cumsum(np.diff(p) * 0.5 * (1 / k[1:] + 1 / k[:-1]))])
    rows = [{"stage": "hydrostatic", "p": pi, "ev": e, "n_broken": round(10 * pi / p[-1])}
            for pi, e in zip(p, ev)]
    rows += [{"stage": "unloading", "p": pi, "ev": ev[-1] * pi / p[-1], "n_broken": 50}
             for pi in p[::-10][1:]]
    return rows


def triaxial_rows(confinement, broken):
    """Hydrostatic to the confinement, then q = 20 GPa x de up to de = 0.01, then
    200 MPa + 0.2 GPa x (de - 0.01) up to de = 0.03; eps1 = 0.004 at the stage's start."""
    rows = [{"stage": "hydrostatic", "p": confinement * f, "eps1": 0.004 * f} for f in
            np.linspace(0, 1, 11)]
    for i, de in enumerate(np.linspace(0, 0.03, 301)[1:]):
        q = 20e9 * de if de <= 0.01 else 200 * MPA + 0.2e9 * (de - 0.01)
        rows.append({"stage": "deviatoric", "eps1": 0.004 + de, "q": q, "p": confinement + q / 3,
                     "n_tension": 5 if i == 150 else 1, "n_broken": broken * (i + 1) / 300})
    return rows


@pytest.fixture(scope="module")
def findings(tmp_path_factory):
    top = tmp_path_factory.mktemp("campaign")
    tests = [{"name": "hydrostatic_650", "folder": "hydrostatic_650", "status": 0},
             {"name": "uniaxial_compression", "folder": "uniaxial_compression", "status": 0},
             {"name": "lost", "folder": "lost", "status": 2}]
    write_test(top, "hydrostatic_650", {"protocol": "hydrostatic", "p_reached": 650 * MPA},
               hydrostatic_rows())
    write_test(top, "uniaxial_compression",
               {"protocol": "uniaxial-compression", "n_links": 1000, "sigma_c": 30 * MPA,
                "peak_q": 30 * MPA, "eps1_at_peak": 0.002, "peak_found": True},
               [{"stage": "compression", "eps1": 0.001 * i, "q": q, "n_broken": b}
                for i, (q, b) in enumerate([(0, 0), (10, 5), (30, 250), (20, 600)])])
    line = {50: (100, 1000), 100: (150, 400), 200: (260, 380)}  # transition p, broken links
    for c, (tp, broken) in line.items():
        name = f"triaxial_{c}"
        tests.append({"name": name, "folder": name, "status": 0})
        write_test(top, name, {"protocol": "triaxial", "confinement": c * MPA,
                               "transition_p": tp * MPA, "transition_q": (20 + 1.5 * tp) * MPA,
                               "transition_eps1": 0.014, "transition_found": True,
                               "peak_q": 204 * MPA, "eps1_at_peak": 0.034, "peak_found": False},
                   triaxial_rows(c * MPA, broken))
    (top / "campaign.json").write_text(json.dumps({"tests": tests}))
    done = subprocess.run([sys.executable, str(SCRIPT), str(top)], capture_output=True,
                          text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    return json.loads((top / "findings.json").read_text()), done.stdout, top


def test_hydrostatic_slope(findings):
    h = findings[0]["hydrostatic"]
    assert h["initial_slope"] == pytest.approx(10e9, rel=1e-3)
    assert h["min_slope_p"] == pytest.approx(200 * MPA, abs=10 * MPA)
    assert 4e9 <= h["min_slope"] <= 4.3e9  # the secant over +-6 rows (15 MPa) about the V
    assert h["rises_again"] and h["top_slope"] > 10e9
    assert h["broken_by_loading"] == 10 and h["broken_by_unloading"] == 40
    assert h["ev_at_p_max"] > 0


def test_plateau_and_peaks(findings):
    f = findings[0]
    p100 = f["plateau"]["at_100mpa"]
    assert p100["test"] == "triaxial_100"
    assert p100["q_rel_change_last40"] == pytest.approx(2.4 / 202.8, rel=0.02)
    assert p100["slope_ratio_last40"] == pytest.approx(0.01, rel=1e-3)
    peaks = {r["test"]: r for r in f["peaks"]["rows"]}
    assert peaks["triaxial_50"]["eps1_at_peak_from_stage"] == pytest.approx(0.03)
    assert [r["test"] for r in f["peaks"]["rows"]][0] == "uniaxial_compression"


def test_transition_line(findings):
    fit = findings[0]["transitions"]["line_fit"]
    assert fit["n"] == 3
    assert fit["a"] == pytest.approx(20 * MPA) and fit["b"] == pytest.approx(1.5)
    assert fit["r2"] == pytest.approx(1.0)
    rows = findings[0]["transitions"]["rows"]
    assert rows[0]["transition_eps1_from_stage"] == pytest.approx(0.01)


def test_counts_and_level_off(findings):
    f = findings[0]
    tension = {r["test"]: r for r in f["tension_vs_confinement"]["rows"]}
    assert tension["triaxial_50"]["n_tension_max"] == 5
    assert tension["triaxial_50"]["n_tension_at_peak"] == 1
    assert tension["triaxial_50"]["tension_share_at_peak"] == pytest.approx(1 / 101)
    level = f["broken_vs_confinement"]["level_off"]
    assert level["change_50_to_100"] == pytest.approx(-0.6)
    assert level["change_100_to_high"] == pytest.approx(-0.05)
    assert level["levels_off"] is True
    u = f["uniaxial_broken"]
    assert u["broken_share_at_peak"] == pytest.approx(0.25) and u["broken_share_end"] == 0.6


def test_missing_inputs_are_skipped(findings):
    f, stdout, top = findings
    assert "skipped" in f["linear_hydrostatic"]
    assert "skipped" in f["fabric_highest_confinement"]
    assert "skipped" in f["nonaffine_displacement"]
    assert "skipping test lost" in stdout
    assert (top / "findings" / "hydrostatic_slope.png").is_file()
