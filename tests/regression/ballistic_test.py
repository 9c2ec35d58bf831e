"""scripts/ballistic.py: the Recht-Ipson fit by hand and on Hanchak et al.'s shots, and the
table and figure of a synthetic campaign folder of impact runs.
Run: /usr/bin/python3 -m pytest -q tests/regression/ballistic_test.py"""
import json
import pathlib
import subprocess
import sys

import numpy as np
import pytest

HERE = pathlib.Path(__file__).resolve().parents[2] / "scripts"
sys.path.insert(0, str(HERE))
import ballistic  # noqa: E402


def test_curve_by_hand():
    # p = 2, a = 0.9, Vbl = 300: at 500 m/s, 0.9 sqrt(500^2 - 300^2) = 0.9 * 400 = 360
    assert ballistic.recht_ipson([500.0], 300.0, 0.9, 2.0)[0] == pytest.approx(360.0, abs=1e-12)
    assert ballistic.recht_ipson([250.0, 300.0], 300.0, 0.9, 2.0).tolist() == [0.0, 0.0]


def test_fit_recovers_a_known_curve():
    vs = np.array([250.0, 320.0, 400.0, 500.0, 650.0, 800.0, 1000.0])
    vr = ballistic.recht_ipson(vs, 331.0, 0.93, 1.8)
    f = ballistic.fit(vs, vr)
    assert f["vbl"] == pytest.approx(331.0, abs=0.01)
    assert f["p"] == pytest.approx(1.8, abs=1e-3)
    assert f["a"] == pytest.approx(0.93, abs=1e-3)
    assert f["rms"] < 0.05


def test_fit_with_p_or_a_fixed():
    vs = np.array([300.0, 400.0, 600.0, 900.0])
    vr = ballistic.recht_ipson(vs, 350.0, 1.0, 2.0)
    f = ballistic.fit(vs, vr, p=2.0, a=1.0)
    assert (f["p"], f["a"]) == (2.0, 1.0)
    assert f["vbl"] == pytest.approx(350.0, abs=0.01)


def test_hanchak_data_fit():
    # the design note's own fit of the 48 MPa shots: 345 m/s, p 1.7, a 0.98; 354 with p = 2
    f = ballistic.fit(*zip(*ballistic.HANCHAK_48))
    assert f["vbl"] == pytest.approx(345.0, abs=2.0)
    assert f["p"] == pytest.approx(1.7, abs=0.05)
    assert f["a"] == pytest.approx(0.98, abs=0.01)
    assert ballistic.fit(*zip(*ballistic.HANCHAK_48), p=2.0)["vbl"] == pytest.approx(354.0, abs=1.0)


def test_two_shots_fix_a_and_p(tmp_path):
    # one stopped, one through at 300 m/s from 400: a = 1, p = 2 give Vbl = sqrt(400^2 - 300^2)
    tests = [write_shot(tmp_path, "slow", 60.0, -2.0, False), write_shot(tmp_path, "fast", 400.0, 300.0, True)]
    (tmp_path / "campaign.json").write_text(json.dumps({"tests": tests}))
    r = ballistic.analyse(str(tmp_path))
    assert (r["fit"]["a"], r["fit"]["p"], r["fit"]["free"]) == (1.0, 2.0, "none")
    assert r["fit"]["vbl"] == pytest.approx(264.575, abs=0.01)
    assert r["bracket"] == [60.0, 400.0]


def test_a_perforation_with_nothing_left_is_no_fit(tmp_path):
    # through, but the residual velocity's window gave <= 0: no curve can be fitted, no crash
    tests = [write_shot(tmp_path, "a", 300.0, 0.0, False), write_shot(tmp_path, "b", 350.0, -1.0, True)]
    (tmp_path / "campaign.json").write_text(json.dumps({"tests": tests}))
    r = ballistic.analyse(str(tmp_path))
    assert r["fit"] is None and r["bracket"] == [350.0, None]


def test_two_through_hold_p(tmp_path):
    # two equations, three unknowns: p is held at 2, and a curve of p = 2 off the grids
    # (Vbl 351.23, a 0.9) comes back, whatever stopped below it
    truth = (351.23, 0.9, 2.0)
    tests = [write_shot(tmp_path, "s", 300.0, 0.0, False)]
    tests += [write_shot(tmp_path, f"v{v}", v, float(ballistic.recht_ipson([v], *truth)[0]), True)
              for v in (500.0, 700.0)]
    (tmp_path / "campaign.json").write_text(json.dumps({"tests": tests}))
    f = ballistic.analyse(str(tmp_path))["fit"]
    assert (f["free"], f["p"]) == ("a", 2.0)
    assert f["vbl"] == pytest.approx(351.23, abs=0.01) and f["a"] == pytest.approx(0.9, abs=1e-4)


def test_unfinished_shots_are_left_out(tmp_path):
    # a run that ended at its duration with the projectile in the slab, and one at max_steps
    # (exit status 3): neither is a stop, so neither moves the bracket or the fit
    tests = [write_shot(tmp_path, "stop", 300.0, 0.0, False),
             write_shot(tmp_path, "time", 340.0, 4.0, False, stopped_by="time"),
             write_shot(tmp_path, "steps", 345.0, 9.0, False, status=3, stopped_by="max_steps"),
             write_shot(tmp_path, "through", 400.0, 200.0, True)]
    (tmp_path / "campaign.json").write_text(json.dumps({"tests": tests}))
    r = ballistic.analyse(str(tmp_path))
    assert [s["outcome"] for s in r["shots"]] == ["stopped", "unfinished", "unfinished", "through"]
    assert r["bracket"] == [300.0, 400.0] and r["bracket_ordered"]
    assert r["fit"]["vbl"] == pytest.approx((400**2 - 200**2) ** 0.5, abs=0.01)  # one through


def test_a_bracket_out_of_order_is_flagged(tmp_path):
    tests = [write_shot(tmp_path, "a", 420.0, 0.0, False), write_shot(tmp_path, "b", 400.0, 100.0, True)]
    (tmp_path / "campaign.json").write_text(json.dumps({"tests": tests}))
    r = ballistic.analyse(str(tmp_path))
    assert r["bracket"] == [420.0, 400.0] and not r["bracket_ordered"]


def test_no_perforation_is_refused():
    with pytest.raises(ValueError):
        ballistic.fit([300.0, 400.0], [0.0, 0.0])


def test_agreement_rule():
    assert ballistic.agreement(606.0, 449.0 + 44.0) is True      # 10 % of 449 is 44.9
    assert ballistic.agreement(606.0, 449.0 + 46.0) is False
    assert ballistic.agreement(434.0, 214.0 - 40.0) is True      # 40 m/s beats 21.4
    assert ballistic.agreement(434.0, 214.0 - 41.0) is False
    assert ballistic.agreement(381.0, 0.0) is None               # below 434 m/s: not judged
    assert ballistic.agreement(500.0, 300.0) is None             # no shot of the data there


def write_shot(root, name, vs, vr, through, status=0, stopped_by=None):
    folder = root / name
    folder.mkdir()
    if stopped_by is None:
        stopped_by = "projectile exit" if through else "projectile stopped"
    impact = {"striking_velocity": vs, "residual_velocity": vr, "perforated": through,
              "stopped_by": stopped_by}
    (folder / "summary.json").write_text(json.dumps({"impact": impact}))
    return {"name": name, "folder": name, "status": status}


def test_campaign_folder(tmp_path):
    truth = (330.0, 0.95, 1.9)
    tests = [write_shot(tmp_path, f"v{v}", float(v),
                        float(ballistic.recht_ipson([v], *truth)[0]) if v > 330 else -3.0, v > 330)
             for v in (301, 360, 434, 606, 746, 1058)]
    tests.append(write_shot(tmp_path, "v749", 749.0, 700.0, True, status=1))  # failed: left out
    (tmp_path / "campaign.json").write_text(json.dumps({"tests": tests}))
    out = subprocess.run([sys.executable, str(HERE / "ballistic.py"), str(tmp_path)], check=True,
                         capture_output=True, text=True).stdout
    result = json.loads((tmp_path / "ballistic.json").read_text())
    assert [s["name"] for s in result["shots"]] == ["v301", "v360", "v434", "v606", "v746", "v1058"]
    assert result["shots"][0]["residual_velocity"] == 0.0   # stopped (a rebound is not a residual)
    assert result["fit"]["vbl"] == pytest.approx(330.0, abs=0.5) and result["fit"]["free"] == "all"
    assert result["bracket"] == [301.0, 360.0]
    assert result["fit"]["vbl_error"] == pytest.approx(330.0 / result["data_fit"]["vbl"] - 1, abs=2e-3)
    assert (tmp_path / "plots" / "ballistic.png").stat().st_size > 10000
    assert "our fit: Vbl 330" in out
