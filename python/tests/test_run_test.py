"""run_test is `demcrete run`: on a quick example it gives the command line's state_hash and
curve.csv to the last written digit, and a dict gives the same bits as its TOML file."""
import json

import numpy as np
import pytest

import demcrete
from conftest import SOURCE, TINY_PACK, TINY_PACK_TOML, cli

EXAMPLE = SOURCE / "examples" / "quick" / "uniaxial_tension.toml"


def csv_text(curve):
    """curve.csv as the command line writes it, from Result.curve"""
    names = list(curve)
    digits = {"unbalanced": ".6g", "rate_factor": ".6g", "E_error": ".6g"}
    lines = [",".join(names)]
    for k in range(len(curve["step"])):
        cells = []
        for name in names:
            v = curve[name][k]
            if name == "stage" or np.issubdtype(curve[name].dtype, np.integer):
                cells.append(str(v))
            else:
                # a body's position and radius at 12 digits (docs/CLI.md)
                position = name.endswith(("_x", "_y", "_z", "_radius"))
                form = ".12g" if position else digits.get(name, ".9g")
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
                           "pressure_rate": "400 GPa/s"},
              "output": {"checkpoint_interval": 1e-3}}
    def progress(p):
        folders = list(scratch.iterdir())
        seen.append((p, folders, [f.name for folder in folders for f in folder.iterdir()]))

    result = demcrete.run_test(config, progress=progress)
    assert result.out is None and list(tmp_path.iterdir()) == []
    made = seen[0][1]
    assert len(made) == 1 and made[0].name.startswith("demcrete-run-")
    assert list(scratch.iterdir()) == []  # made, and removed
    # and no checkpoint was written there, whatever the config's checkpoint_interval
    assert "curve.csv" in seen[-1][2]
    assert not any(name.startswith("checkpoint") for _, _, names in seen for name in names)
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

    config = {"pack": TINY_PACK, "simulation": {"record_interval": 20},
              "protocol": {"type": "hydrostatic"}}
    out = tmp_path / "out"
    with pytest.raises(Stop):
        demcrete.run_test(config, out=out, progress=progress)
    # no results, but what the test wrote as it ran stays: curve.csv to the row where it
    # stopped, the snapshot of the start and its collections
    assert not (out / "summary.json").exists() and not (out / "config.resolved.toml").exists()
    rows = (out / "curve.csv").read_text().splitlines()
    assert rows[0].startswith("step,") and [int(r.split(",")[0]) for r in rows[1:]] == \
        list(range(0, 100, 20))  # the row where it stopped is not written
    assert (out / "snapshots" / "spheres_000000000.vtp").exists()
    assert (out / "spheres.pvd").read_text().count("<DataSet") == 1
    assert (out / "interactions.pvd").exists()
    assert not (out / "checkpoint").exists()  # none due yet (every 300 s)


RESUMED = {"pack": TINY_PACK, "simulation": {"record_interval": 20},
           "protocol": {"type": "hydrostatic", "p_max": "20 MPa", "pressure_rate": "100 GPa/s"},
           "output": {"snapshot_interval": 200, "checkpoint_interval": 0.01}}
RESUMED_TOML = TINY_PACK_TOML + (
    '[simulation]\nrecord_interval = 20\n[protocol]\ntype = "hydrostatic"\np_max = "20 MPa"\n'
    'pressure_rate = "100 GPa/s"\n[output]\nsnapshot_interval = 200\n'
    'checkpoint_interval = 0.01\n')


def test_resume_continues_a_stopped_test_to_the_same_bits(tmp_path):
    whole = demcrete.run_test(RESUMED, out=tmp_path / "whole", plot=False)
    out = tmp_path / "stopped"

    class Stop(Exception):
        pass

    def progress(p):
        if (out / "checkpoint").exists() and p["step"] >= 200:
            raise Stop(p["step"])

    with pytest.raises(Stop) as stopped:
        demcrete.run_test(RESUMED, out=out, plot=False, progress=progress)
    assert stopped.value.args[0] < whole.summary["steps"]
    assert (out / "checkpoint").exists() and not (out / "summary.json").exists()
    # a checkpoint of this module's build: the command line refuses it, in one line, and
    # leaves it as it was
    (tmp_path / "run.toml").write_text(RESUMED_TOML)
    bytes_before = (out / "checkpoint").read_bytes()
    refused = cli("run", tmp_path / "run.toml", "--out", out, "--resume", "--no-plot",
                  check=False)
    assert refused.returncode != 0 and "build of demcrete" in refused.stderr
    assert len(refused.stderr.strip().splitlines()) == 1, refused.stderr
    assert (out / "checkpoint").read_bytes() == bytes_before
    # run_test continues it to the bits of the test never stopped
    resumed = demcrete.run_test(RESUMED, out=out, plot=False, resume=True)
    assert resumed.summary["state_hash"] == whole.summary["state_hash"]
    assert list(resumed.curve) == list(whole.curve)
    for name, column in whole.curve.items():
        assert np.array_equal(resumed.curve[name], column), name
    for name in ("curve.csv", "spheres.pvd", "interactions.pvd"):
        assert (out / name).read_text() == (tmp_path / "whole" / name).read_text(), name
    assert not (out / "checkpoint").exists()  # done: nothing more to resume
    with pytest.raises(demcrete.ConfigError, match="run_test resume = True: without out="):
        demcrete.run_test(RESUMED, resume=True)
