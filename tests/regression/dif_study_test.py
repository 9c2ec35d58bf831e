"""scripts/dif_study.py: the codes' DIF curves by hand, and the DIF of a synthetic campaign
folder of uniaxial tests at several strain rates.
Run: /usr/bin/python3 -m pytest -q tests/regression/dif_study_test.py"""
import json
import pathlib
import subprocess
import sys

import pytest

HERE = pathlib.Path(__file__).resolve().parents[2] / "scripts"
sys.path.insert(0, str(HERE))
import dif_study  # noqa: E402


def test_mc2010_by_hand():
    # compression: (30 / 30e-6)^0.014 = 1e6^0.014 = 1.2134; 0.012 (100 / 30e-6)^(1/3) = 1.7926
    assert dif_study.mc2010_compression([30.0, 100.0]).tolist() == pytest.approx([1.2134, 1.7926], abs=1e-4)
    # tension: (10 / 1e-6)^0.018 = 1e7^0.018 = 1.3366; 0.0062 (100 / 1e-6)^(1/3) = 2.8778
    assert dif_study.mc2010_tension([10.0, 100.0]).tolist() == pytest.approx([1.3366, 2.8778], abs=1e-4)
    assert dif_study.mc2010_compression([30e-6])[0] == pytest.approx(1.0)
    assert dif_study.mc2010_tension([1e-6])[0] == pytest.approx(1.0)


def test_mc90_by_hand():
    # fc = 48 MPa: alpha = 1 / (5 + 9 * 4.8) = 1 / 48.2; at 1 1/s (1 / 30e-6)^(1.026 / 48.2) = 1.2482
    # (the design note's check against lsdynamat's HAN92_KCC.k: 1.248, 1.342, 2.004)
    got = dif_study.mc90_compression([1.0, 30.0, 100.0], 48e6).tolist()
    assert got == pytest.approx([1.2482, 1.3419, 2.0045], abs=1e-4)
    # tension: delta = 1 / (10 + 6 * 4.8) = 0.025773; at 1 1/s (1 / 3e-6)^(1.016 delta) = 1.3951;
    # at 100 1/s beta (100 / 3e-6)^(1/3), log10 beta = 7.11 delta - 2.33 = -2.14675,
    # beta = 0.0071326, (3.333e7)^(1/3) = 321.83: 2.2955
    assert dif_study.mc90_tension([1.0, 100.0], 48e6).tolist() == pytest.approx([1.3951, 2.2955], abs=1e-4)


def write_test(root, name, kind, rate, strength, status=0, rate_law=None):
    folder = root / name
    folder.mkdir()
    key = "sigma_c" if kind == "uniaxial-compression" else "sigma_t"
    (folder / "summary.json").write_text(json.dumps({"protocol": kind, key: strength}))
    material = f"[material]\ntensile_rate_law = '{rate_law}'\n" if rate_law else "[material]\nyoung = 1e9\n"
    (folder / "config.resolved.toml").write_text(
        material + f"[protocol]\ntype = '{kind}'\nstrain_rate = {rate}\n")
    return {"name": name, "folder": name, "status": status}


def test_campaign_folder(tmp_path):
    tests = [write_test(tmp_path, "c10", "uniaxial-compression", 10.0, 60e6),
             write_test(tmp_path, "c01", "uniaxial-compression", 0.1, 48e6),
             write_test(tmp_path, "t01", "uniaxial-tension", 0.1, 3.5e6),
             write_test(tmp_path, "t100", "uniaxial-tension", 100.0, 7.0e6),
             write_test(tmp_path, "t1000", "uniaxial-tension", 1000.0, 9.0e6, status=1),  # failed
             # the rate law's: a series of its own, over its own slowest test
             write_test(tmp_path, "r01", "uniaxial-tension", 0.1, 4.0e6, rate_law="mc2010"),
             write_test(tmp_path, "r10", "uniaxial-tension", 10.0, 5.0e6, rate_law="mc2010")]
    (tmp_path / "campaign.json").write_text(json.dumps({"tests": tests}))
    out = subprocess.run([sys.executable, str(HERE / "dif_study.py"), str(tmp_path)], check=True,
                         capture_output=True, text=True).stdout
    r = json.loads((tmp_path / "dif.json").read_text())
    assert [t["name"] for t in r["compression"]["tests"]] == ["c01", "c10"]
    assert r["compression"]["tests"][1]["dif"] == pytest.approx(1.25)
    assert [t["dif"] for t in r["tension"]["tests"]] == pytest.approx([1.0, 2.0])
    # the code's DIF over the same reference rate
    assert r["tension"]["tests"][1]["mc2010"] == pytest.approx(
        float(dif_study.mc2010_tension([100.0])[0] / dif_study.mc2010_tension([0.1])[0]))
    assert [t["name"] for t in r["tension_rate_law"]["tests"]] == ["r01", "r10"]
    assert r["tension_rate_law"]["tests"][1]["dif"] == pytest.approx(1.25)
    assert "compression_rate_law" not in r
    assert (tmp_path / "plots" / "dif.png").stat().st_size > 10000
    assert "DIF 2.000" in out
