"""run_campaign, calibrate and make_targets are the command line's campaign, calibrate and
targets: from a dict (relative paths from the current folder) as from a file, the same
checks, and campaign tests that run the built demcrete binary."""
import json
import os
import time

import pytest

import demcrete
from conftest import TINY_PACK, cli


def test_a_campaign_from_a_dict(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "calibrated.toml").write_text('[material]\ntensile_strength = "5 MPa"\n')
    lines = []
    campaign = {
        "pack": TINY_PACK, "material": {"file": "calibrated.toml"},
        "simulation": {"record_interval": 50}, "output": {"snapshots": False},
        "test": [{"name": "hydro", "protocol": {"type": "hydrostatic", "p_max": "20 MPa",
                                                "pressure_rate": "400 GPa/s"}},
                 {"name": "tension", "protocol": {"type": "uniaxial-tension",
                                                  "strain_rate": "2 1/s"}}]}
    outcome = demcrete.run_campaign(campaign, "out", jobs=2, log=lines.append)
    assert outcome["tests"] == 2 and outcome["failed"] == 0
    assert (tmp_path / "out" / "report.html").exists()
    assert any("hydro done" in line for line in lines)
    record = json.loads((tmp_path / "out" / "campaign.json").read_text())
    assert record["campaign"].startswith("a Python dict")
    assert record["material_file"] == str(tmp_path / "calibrated.toml")
    # the tests ran the binary, with the material file read from the current folder
    config = (tmp_path / "out" / "tension" / "config.toml").read_text()
    assert "tensile_strength = '5 MPa'" in config
    summary = json.loads((tmp_path / "out" / "tension" / "summary.json").read_text())
    assert summary["protocol"] == "uniaxial-tension"
    # the same test run alone gives the same bits
    alone = cli("run", tmp_path / "out" / "tension" / "config.toml", "--out", tmp_path / "alone",
                "--no-plot")
    assert json.loads(alone.stdout)["state_hash"] == summary["state_hash"]


def test_a_raising_log_stops_the_campaign_and_propagates_unchanged(tmp_path):
    class Raised(Exception):
        pass

    raised = Raised("from the log")
    lines = []

    def log(line):
        lines.append(line)
        if "started" in line:
            raise raised

    campaign = {"pack": TINY_PACK, "output": {"snapshots": False},
                "test": [{"name": f"t{k}", "protocol": {"type": "hydrostatic"}}
                         for k in range(3)]}
    start = time.monotonic()
    with pytest.raises(Raised) as e:
        demcrete.run_campaign(campaign, tmp_path / "out", jobs=2, log=log)
    assert e.value is raised
    assert len(lines) == 1 and "t0 started" in lines[0]  # no line after it raised
    assert time.monotonic() - start < 30  # stopped, the tests not run to their end
    with pytest.raises(ChildProcessError):  # and no child run left behind
        os.waitpid(-1, os.WNOHANG)


def test_campaign_errors_are_the_command_lines(tmp_path):
    bad = {"pack": TINY_PACK, "test": [{"name": "a b", "protocol": {"type": "hydrostatic"}}]}
    with pytest.raises(demcrete.ConfigError, match=r'test\[0\].name = "a b": allowed: a unique'):
        demcrete.run_campaign(bad, tmp_path / "out")
    (tmp_path / "bad.toml").write_text('[pack]\nn_particles = 300\n[[test]]\nname = "a b"\n'
                                       '[test.protocol]\ntype = "hydrostatic"\n')
    r = cli("campaign", tmp_path / "bad.toml", "--out", tmp_path / "out", check=False)
    with pytest.raises(demcrete.ConfigError) as e:
        demcrete.run_campaign(tmp_path / "bad.toml", tmp_path / "out")
    assert r.stderr.strip() == f"demcrete: error: {e.value}"


def test_calibration_errors_are_the_command_lines(tmp_path):
    text = ('[pack]\nn_particles = 300\n[targets]\nyoung = "30 GPa"\n'
            '[stages.elastic]\nfree = ["young", "alphas"]\n')
    (tmp_path / "bad.toml").write_text(text)
    r = cli("calibrate", tmp_path / "bad.toml", "--out", tmp_path / "out", check=False)
    assert r.returncode == 2
    config = {"pack": {"n_particles": 300}, "targets": {"young": "30 GPa"},
              "stages": {"elastic": {"free": ["young", "alphas"]}}}
    for call in (demcrete.calibrate, demcrete.make_targets):
        with pytest.raises(demcrete.ConfigError) as e:
            call(config, tmp_path / "out")
        assert r.stderr.strip() == f"demcrete: error: {e.value}"
