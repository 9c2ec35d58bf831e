"""scripts/paper_findings.py on a synthetic campaign folder with hand-known answers: a
hydrostatic curve whose tangent slope drops from 10 to 4 GPa at 200 MPa and rises to
12 GPa, triaxial tests whose q plateaus with a known slope, transitions on a known line,
broken links that level off, a uniaxial test with a known broken share; no snapshots
(those findings must be skipped, not crash) and one listed test whose folder is missing;
and a five-sphere test with .vtp snapshots: the fabric of three links and the links the
unloading breaks, by hand.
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


def write_vtp(path, points, point_arrays=(), lines=None, cell_arrays=()):
    """A .vtp as demcrete writes them: XML, then raw appended data, each array a UInt64 byte
    count and its bytes."""
    blobs, offset = [], 0

    def array(name, values, vtk, dtype, components=1):
        nonlocal offset
        data = np.asarray(values, dtype).tobytes()
        blobs.append(np.uint64(len(data)).tobytes() + data)
        entry = (f'<DataArray type="{vtk}" Name="{name}" NumberOfComponents="{components}" '
                 f'format="appended" offset="{offset}"/>')
        offset += 8 + len(data)
        return entry

    kinds = {"f": ("Float64", "<f8"), "i": ("Int32", "<i4")}
    point_xml = "".join(array(n, v, *kinds[k], c) for n, v, k, c in point_arrays)
    cell_xml = "".join(array(n, v, *kinds[k]) for n, v, k in cell_arrays)
    points_xml = array("Points", points, "Float64", "<f8", 3)
    lines_xml = ""
    if lines is not None:
        lines_xml = (array("connectivity", np.ravel(lines), "Int64", "<i8") +
                     array("offsets", 2 * np.arange(1, len(lines) + 1), "Int64", "<i8"))
    head = ('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0" '
            'byte_order="LittleEndian" header_type="UInt64"><PolyData>'
            f'<Piece NumberOfPoints="{len(points)}" NumberOfLines="{0 if lines is None else len(lines)}">'
            f"<PointData>{point_xml}</PointData><CellData>{cell_xml}</CellData>"
            f"<Points>{points_xml}</Points><Lines>{lines_xml}</Lines></Piece></PolyData>\n")
    path.write_bytes(head.encode() + b'<AppendedData encoding="raw">_' + b"".join(blobs) +
                     b"</AppendedData></VTKFile>\n")


def test_snapshots_fabric_and_the_links_the_unloading_breaks(tmp_path):
    """Five spheres, three links from sphere 0: along y (normal force 3 N), x (1 N), z (1 N),
    all hardening at the deviatoric stage's end; the y link broken at the end of the axial
    unloading, the x link gone at the end of the confinement unloading."""
    top = tmp_path / "campaign"
    top.mkdir()
    stages = ["hydrostatic", "deviatoric", "axial unloading", "confinement unloading"]
    write_test(top, "t650", {"protocol": "triaxial", "confinement": 650 * MPA,
                             "analysed_stages": {"loading": {"name": "deviatoric"}}},
               [{"stage": s, "p": 650 * MPA, "q": 10 * MPA * k} for k, s in enumerate(stages)])
    (top / "campaign.json").write_text(json.dumps({"tests": [{"name": "t650", "folder": "t650",
                                                              "status": 0}]}))
    snaps = top / "t650" / "snapshots"
    snaps.mkdir()
    x = np.array([[0, 0, 0], [0, 1, 0], [1, 0, 0], [0, 0, 1], [1, 1, 0]], float) * 1e-3
    lines = np.array([[0, 1], [0, 2], [0, 3]])
    states = {"hydrostatic": [3, 3, 3], "deviatoric": [3, 3, 3], "axial unloading": [5, 3, 3]}
    for k, stage in enumerate(stages):
        step = f"{100 * k:09d}"
        moved = x + 1e-6 * k * np.array([[1, 0, 0]]) * (x[:, 1:2] > 0)  # a non-affine shear
        write_vtp(snaps / f"spheres_{step}.vtp", moved,
                  [("radius", [2e-4] * 5, "f", 1), ("displacement", moved - x, "f", 3),
                   ("sample_index", [4, 3, 2, 1, 0], "i", 1)])
        keep = lines if stage != "confinement unloading" else lines[[0, 2]]
        state = states.get(stage, [5, 3])
        write_vtp(snaps / f"interactions_{step}.vtp", moved, lines=keep,
                  cell_arrays=[("normal_force", [3.0, 1.0, 1.0][:len(keep)], "f"),
                               ("state", state, "i"), ("link", [1] * len(keep), "i")])
    done = subprocess.run([sys.executable, str(SCRIPT), str(top), "--run",
                           f"triaxial_650_unload={top / 't650'}"], capture_output=True, text=True,
                          timeout=60)
    assert done.returncode == 0, done.stderr
    f = json.loads((top / "findings.json").read_text())
    hard = f["fabric_highest_confinement"]["hardening"]
    assert hard["by_count"]["cos2_y"] == pytest.approx(1 / 3)
    assert hard["by_force"]["cos2_y"] == pytest.approx(3 / 5)
    first, then = f["unloading_cracks"]["stages"]
    assert (first["n_intact_before"], first["n_broken"]) == (3, 1)
    assert first["cos2_y_broken"] == pytest.approx(1.0)
    assert first["cos2_y_intact"] == pytest.approx(1 / 3)
    assert (then["n_intact_before"], then["n_broken"]) == (2, 1)  # the x link, gone
    assert then["cos2_y_broken"] == pytest.approx(0.0)
    assert f["unloading_cracks"]["n_broken_by_unloading"] == 2
    assert "skipped" not in f["nonaffine_displacement"]
