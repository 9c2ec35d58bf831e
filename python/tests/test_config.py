"""Configs from Python: dicts go through the readers of TOML files, with the same checks and
the same one-line messages as the command line; ConfigError is a ValueError."""
import pathlib

import numpy as np
import pytest

import demcrete
from conftest import TINY_PACK, TINY_PACK_TOML, cli


def cli_error(tmp_path, text):
    """the command line's message for a run config: what follows 'demcrete: error: '"""
    config = tmp_path / "bad.toml"
    config.write_text(text)
    r = cli("run", config, "--out", tmp_path / "out", check=False)
    assert r.returncode == 2, r.stderr
    line, = r.stderr.strip().splitlines()
    assert line.startswith("demcrete: error: ")
    return line[len("demcrete: error: "):]


def test_config_error_is_a_value_error():
    assert issubclass(demcrete.ConfigError, ValueError)
    assert issubclass(demcrete.SimulationError, RuntimeError)


def test_a_bad_key_gives_the_command_lines_message(tmp_path):
    expected = cli_error(tmp_path, TINY_PACK_TOML + '[material]\nyoungs = "25 GPa"\n'
                                                    '[protocol]\ntype = "hydrostatic"\n')
    assert "material.youngs" in expected
    with pytest.raises(demcrete.ConfigError) as run:
        demcrete.run_test({"pack": TINY_PACK, "material": {"youngs": "25 GPa"},
                           "protocol": {"type": "hydrostatic"}})
    assert str(run.value) == expected
    with pytest.raises(demcrete.ConfigError) as material:
        demcrete.Material(youngs="25 GPa")
    assert str(material.value) == expected


def test_a_bad_unit_gives_the_command_lines_message(tmp_path):
    expected = cli_error(tmp_path, TINY_PACK_TOML + '[protocol]\ntype = "uniaxial-tension"\n'
                                                    'strain_rate = "2 MPa"\n')
    assert 'protocol.strain_rate = "2 MPa"' in expected and "1/s" in expected
    with pytest.raises(demcrete.ConfigError) as e:
        demcrete.run_test({"pack": TINY_PACK,
                           "protocol": {"type": "uniaxial-tension", "strain_rate": "2 MPa"}})
    assert str(e.value) == expected
    expected = cli_error(tmp_path, TINY_PACK_TOML + '[material]\nyoung = "25 GPx"\n'
                                                    '[protocol]\ntype = "hydrostatic"\n')
    with pytest.raises(demcrete.ConfigError) as e:
        demcrete.Material({"young": "25 GPx"})
    assert str(e.value) == expected


def test_a_bad_stage_names_it_as_the_command_line_does(tmp_path):
    stage = '[[protocol.stage]]\nname = "shear"\naxial = { strain_rate = 1 }\n' \
            'lateral = { ratio = -1 }\nuntil = { steps = 10 }\n'
    expected = cli_error(tmp_path, TINY_PACK_TOML + '[protocol]\ntype = "path"\n' + stage)
    with pytest.raises(demcrete.ConfigError) as e:
        demcrete.run_test({"pack": TINY_PACK, "protocol": {"type": "path", "stage": [
            {"name": "shear", "axial": {"strain_rate": 1}, "lateral": {"ratio": -1},
             "until": {"steps": 10}}]}})
    assert str(e.value) == expected


def test_values_units_and_types():
    m = demcrete.Material(young="30 GPa", friction_angle_link=np.float64(25.0), alpha=2)
    assert m.young == 30e9 and m.friction_angle_link == 25.0 and m.alpha == 2.0
    assert not m.interaction_range_given
    assert demcrete.Material(interaction_range=1.4).interaction_range_given
    assert demcrete.Material({"young": "1 GPa"}, young="2 GPa").young == 2e9  # keywords win
    assert demcrete.Material(young=None).young == demcrete.Material().young  # None: absent
    assert m.as_dict()["young"] == 30e9
    with pytest.raises(demcrete.ConfigError, match=r"material\.young = \[ 1, 2 \]: wrong type"):
        demcrete.Material(young=[1, 2])
    with pytest.raises(demcrete.ConfigError, match=r"material\.young = <object.*wrong type"):
        demcrete.Material(young=object())
    with pytest.raises(demcrete.ConfigError, match="out of range"):
        demcrete.Material(friction_angle_link=95)
    with pytest.raises(demcrete.ConfigError, match="run_test config = 42: allowed: the path of a TOML file, or a dict"):
        demcrete.run_test(42)


def test_a_material_file_reads_as_in_a_config(tmp_path):
    (tmp_path / "calibrated.toml").write_text('[material]\ntensile_strength = "5 MPa"\n')
    m = demcrete.Material(file=tmp_path / "calibrated.toml", cohesion="3 MPa")
    assert m.tensile_strength == 5e6 and m.cohesion == 3e6


def test_pack_from_keywords_a_dict_or_a_file(tmp_path):
    a = demcrete.pack(TINY_PACK)
    b = demcrete.pack(**TINY_PACK)
    (tmp_path / "p.toml").write_text(TINY_PACK_TOML)
    c = demcrete.pack(tmp_path / "p.toml")
    assert len(a) == 300 and a.report["n_particles"] == 300
    assert np.array_equal(a.positions, b.positions) and np.array_equal(a.positions, c.positions)
    with pytest.raises(demcrete.ConfigError, match="pack.compacity = 0.7: out of range"):
        demcrete.pack(compacity=0.7)


def test_samples_round_trip(tmp_path, tiny_sample):
    tiny_sample.save(tmp_path / "s.sample")
    back = demcrete.Sample.load(tmp_path / "s.sample")
    assert np.array_equal(back.positions, tiny_sample.positions)
    assert np.array_equal(back.radii, tiny_sample.radii) and back.box == tiny_sample.box
    tiny_sample.to_text(str(tmp_path / "s.txt"))
    text = demcrete.Sample.from_text(tmp_path / "s.txt", box=["20 mm", "40 mm", "20 mm"])
    assert np.array_equal(text.positions, tiny_sample.positions)
    assert text.box == ((0, 0, 0), (0.02, 0.04, 0.02)) and text.seed == 0
    assert demcrete.Sample.from_text(tmp_path / "s.txt").box != text.box  # the bounding box
    # the command line reads what Python wrote
    r = cli("bench", "--sample", tmp_path / "s.sample", "--steps", 1)
    assert '"n_particles": 300' in r.stdout
    (tmp_path / "broken.sample").write_text("demcrete-sample 1\nbox 0 0 0 1 1 1\n")
    with pytest.raises(demcrete.ConfigError, match="broken.sample"):
        demcrete.Sample.load(pathlib.Path(tmp_path / "broken.sample"))
