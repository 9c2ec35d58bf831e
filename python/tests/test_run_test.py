"""run_test is `demcrete run`: on a quick example it gives the command line's state_hash and
curve.csv to the last written digit, and a dict gives the same bits as its TOML file."""
import json

import numpy as np
import pytest

import demcrete
from conftest import SOURCE, TINY_PACK, cli

EXAMPLE = SOURCE / "examples" / "quick" / "uniaxial_tension.toml"


def csv_text(curve):
    """curve.csv as the command line writes it, from Result.curve"""
    names = list(curve)
    digits = {"unbalanced": ".6g", "rate_factor": ".6g"}
    lines = [",".join(names)]
    for k in range(len(curve["step"])):
        cells = []
        for name in names:
            v = curve[name][k]
            if name == "stage" or np.issubdtype(curve[name].dtype, np.integer):
                cells.append(str(v))
            else:
                form = ".12g" if name.endswith("_position") else digits.get(name, ".9g")
                cells.append(format(float(v), form))
        lines.append(",".join(cells))
    return "\n".join(lines) + "\n"


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    folder = tmp_path_factory.mktemp("runs")
    cli("run", EXAMPLE, "--out", folder / "cli", "--threads", "1", "--no-plot")
    result = demcrete.run_test(EXAMPLE, out=folder / "python", threads=1, plot=False)
    return folder, result


def test_the_same_state_hash_as_the_command_line(runs):
    folder, result = runs
    summary = json.loads((folder / "cli" / "summary.json").read_text())
    assert result.summary["state_hash"] == summary["state_hash"]
    assert result.summary["steps"] == summary["steps"] and result.finished
    assert result.summary["sigma_t"] == summary["sigma_t"]
    assert json.loads((folder / "python" / "summary.json").read_text())["state_hash"] == \
        summary["state_hash"]


def test_the_same_curve_values_as_the_command_line(runs):
    folder, result = runs
    text = (folder / "cli" / "curve.csv").read_text()
    assert csv_text(result.curve) == text
    # and the arrays hold the full doubles the CSV rounds
    table = np.genfromtxt(folder / "cli" / "curve.csv", delimiter=",", names=True, dtype=None,
                          encoding="utf-8")
    assert list(result.curve) == list(table.dtype.names)
    for name in ("eps1", "s1", "q", "ev_in"):
        assert np.allclose(result.curve[name], table[name], rtol=1e-8, atol=1e-300)
    assert result.curve["n_broken"].dtype.kind == "i" and result.curve["n_broken"][-1] > 0
    assert set(result.curve["stage"]) == {"tension"}


def test_files_only_when_asked(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    scratch = tmp_path.parent / (tmp_path.name + "-tmp")  # where the scratch folder goes
    scratch.mkdir()
    monkeypatch.setenv("TMPDIR", str(scratch))
    seen = []
    config = {"pack": TINY_PACK, "simulation": {"record_interval": 50},
              "protocol": {"type": "hydrostatic", "p_max": "20 MPa",
                           "pressure_rate": "400 GPa/s"}}
    result = demcrete.run_test(config,
                               progress=lambda p: seen.append((p, list(scratch.iterdir()))))
    assert result.out is None and list(tmp_path.iterdir()) == []
    made = seen[0][1]
    assert len(made) == 1 and made[0].name.startswith("demcrete-run-")
    assert list(scratch.iterdir()) == []  # made, and removed
    assert seen[-1][0]["stage_done"] and seen[-1][0]["name"] == "hydrostatic"
    assert result.summary["snapshots"] == 0
    # a dict gives the bits of the same config as a file
    (tmp_path / "hydro.toml").write_text(
        '[pack]\nn_particles = 300\nbox = ["20 mm", "40 mm", "20 mm"]\ncompacity = 0.55\n'
        'seed = 2\n[simulation]\nrecord_interval = 50\n[protocol]\ntype = "hydrostatic"\n'
        'p_max = "20 MPa"\npressure_rate = "400 GPa/s"\n')
    from_file = demcrete.run_test("hydro.toml", out="out")
    assert from_file.summary["state_hash"] == result.summary["state_hash"]
    for name in ("curve.csv", "summary.json", "config.resolved.toml", "sample.sample",
                 "spheres.pvd", "plots/overview.png"):
        assert (tmp_path / "out" / name).exists(), name


def test_max_steps_warns_and_keeps_the_results():
    config = {"pack": TINY_PACK, "protocol": {"type": "hydrostatic", "max_steps": 30}}
    with pytest.warns(RuntimeWarning, match="max_steps = 30"):
        result = demcrete.run_test(config)
    assert not result.finished and result.summary["max_steps_reached"]
    assert result.curve["step"][-1] == 30


def test_a_raising_progress_function_stops_the_test(tmp_path):
    class Stop(Exception):
        pass

    def progress(p):
        if p["step"] >= 100:
            raise Stop(p["step"])

    config = {"pack": TINY_PACK, "protocol": {"type": "hydrostatic"}}
    with pytest.raises(Stop):
        demcrete.run_test(config, out=tmp_path / "out", progress=progress)
    assert not (tmp_path / "out" / "summary.json").exists()  # nothing half written
