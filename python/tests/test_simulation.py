"""A Simulation driven from Python gives the bits of the same path run from a config (and
of `demcrete bench`), and its controls, measures, plates, interactions and snapshots say
what the library holds."""
import numpy as np
import pytest

import demcrete
from conftest import TINY_PACK, cli

STEPS = 1500  # past a time-step check (every 1,000 steps)


def path(stage, record_interval=50):
    return {"pack": TINY_PACK, "simulation": {"record_interval": record_interval},
            "output": {"snapshots": False}, "protocol": {"type": "path", "stage": [stage]}}


def test_a_strain_path_step_by_step_gives_the_configs_bits(tiny_sample):
    result = demcrete.run_test(path({"name": "oedometric", "axial": {"strain_rate": "10 1/s"},
                                     "lateral": {"fixed": True}, "until": {"steps": STEPS}}))
    sim = demcrete.Simulation(tiny_sample)
    sim.set_axis("lateral", fixed=True)
    sim.set_axis("axial", strain_rate="10 1/s")
    for _ in range(STEPS):
        sim.step()
    assert sim.steps == STEPS
    assert sim.state_hash() == result.summary["state_hash"]
    # the macroscopic state of the last row, to the bit
    measured = sim.measure()
    assert set(measured) == set(result.curve) - {"stage", "rate_factor"}
    for name, value in measured.items():
        assert value == result.curve[name][-1], name
    assert measured["s1"] > 0 and measured["s2"] > 0  # oedometric: the fixed plates push


def test_a_stress_ramp_from_python_gives_the_configs_bits(tiny_sample):
    final, rate = 10e6, 400e9
    goal = {"stress": final, "stress_rate": rate}
    result = demcrete.run_test(path({"name": "ramp", "axial": goal, "lateral": goal,
                                     "until": {"steps": 300}}))
    sim = demcrete.Simulation(tiny_sample)
    target = sim.measure()["s1"]  # the ramp starts from the stress measured at the start
    fed = []  # (target, p) after each step on the ramp
    for _ in range(300):
        ahead = min(final, target + rate * 1.0 * sim.dt)  # the runner's ramp, rate factor 1
        moving = (ahead - target) / sim.dt  # its advance over the step, fed forward
        target = ahead
        sim.set_axis("axial", stress=target, stress_rate=moving)
        sim.set_axis("lateral", stress=target, stress_rate=moving)
        sim.step()
        fed.append((target, sim.measure()["p"]))
    assert sim.state_hash() == result.summary["state_hash"]
    assert sim.measure()["p"] == result.curve["p"][-1] > 1e6
    # without the feed forward, the plain servo: other bits, and it trails the ramp
    plain = demcrete.Simulation(tiny_sample)
    target = plain.measure()["s1"]
    trailing = []
    for _ in range(300):
        target = min(final, target + rate * 1.0 * plain.dt)
        plain.set_axis("axial", stress=target)
        plain.set_axis("lateral", stress=target)
        plain.step()
        trailing.append((target, plain.measure()["p"]))
    assert plain.state_hash() != result.summary["state_hash"]
    middle = [k for k, (t, _) in enumerate(fed) if 0.4 * final < t < 0.6 * final]
    assert len(middle) > 5
    for k in middle:
        assert abs(fed[k][1] - fed[k][0]) < abs(trailing[k][1] - trailing[k][0]), k


def test_a_ratio_from_python_gives_the_configs_bits(tiny_sample):
    k = 0.5
    result = demcrete.run_test(path({"name": "proportional", "axial": {"strain_rate": "1 1/s"},
                                     "lateral": {"ratio": k}, "until": {"steps": 300}}))
    sim = demcrete.Simulation(tiny_sample)
    before = last = sim.measure()["s1"]
    for _ in range(300):
        # the axial stress measured after the last step, and its change over that step
        sim.set_axis("axial", strain_rate=1.0)
        sim.set_axis("lateral", stress=k * last, stress_rate=k * (last - before) / sim.dt)
        sim.step()
        before, last = last, sim.measure()["s1"]
    assert sim.state_hash() == result.summary["state_hash"]


def test_the_bench_setup_gives_the_bench_bits(tiny_sample, tmp_path):
    tiny_sample.save(tmp_path / "s.sample")
    bench = cli("bench", "--sample", tmp_path / "s.sample", "--steps", 50, "--threads", 1)
    sim = demcrete.Simulation(tiny_sample, settings={"time_step_safety": 0.5}, plates=False)
    velocities = np.zeros((len(tiny_sample), 3))
    (lo, hi) = tiny_sample.box
    velocities[:, 1] = -10.0 * (tiny_sample.positions[:, 1] - 0.5 * (lo[1] + hi[1]))
    sim.set_velocities(velocities)
    assert np.array_equal(sim.velocities, velocities)
    sim.step(50)
    assert f'"state_hash": "{sim.state_hash()}"' in bench.stdout
    with pytest.raises(RuntimeError, match="no bodies"):
        sim.measure()
    with pytest.raises(RuntimeError, match="no bodies"):
        sim.set_axis("y", fixed=True)


def test_controls_per_axis_and_per_body(tiny_sim):
    tiny_sim.set_body("x_lo", velocity="1 mm/s")
    tiny_sim.set_body(5, stress="2 MPa")
    tiny_sim.set_axis("y", strain_rate=1.0)
    tiny_sim.set_axis("x", removed=True)
    plates = {p["name"]: p for p in tiny_sim.bodies()}
    assert [p["name"] for p in tiny_sim.bodies()] == list(demcrete.PLATES)
    assert all(p["shape"] == "plane" for p in plates.values())
    assert not plates["x_lo"]["active"] and not plates["x_hi"]["active"]
    assert plates["z_hi"]["mode"] == "stress" and plates["z_hi"]["target"] == 2e6
    assert plates["z_lo"]["mode"] == "fixed" and plates["z_lo"]["active"]
    assert plates["y_hi"]["normal"] == (0, 1, 0) and plates["y_lo"]["normal"][1] == -1
    # a strain rate moves each platen at half the rate times the sample's length
    assert plates["y_lo"]["mode"] == "velocity" and plates["y_lo"]["target"] == 0.5 * 1.0 * 0.04
    tiny_sim.step(20)
    plates = {p["name"]: p for p in tiny_sim.bodies()}
    assert plates["y_hi"]["position"][1] < 0.04 and plates["y_lo"]["position"][1] > 0
    assert plates["y_lo"]["velocity"][1] > 0 and plates["y_hi"]["velocity"][1] < 0
    assert plates["y_hi"]["area"] == pytest.approx(
        (plates["x_hi"]["position"][0] - plates["x_lo"]["position"][0])
        * (plates["z_hi"]["position"][2] - plates["z_lo"]["position"][2]), rel=1e-15)
    assert plates["x_lo"]["normal_force"] == 0  # removed
    # removed lateral plates: the lateral strains are the interior's (as in uniaxial tests)
    m = tiny_sim.measure()
    assert m["eps2"] == m["eps2_in"] and m["s2"] == 0


@pytest.mark.parametrize("call, message", [
    (lambda s: s.set_axis("w", fixed=True), 'set_axis axis = "w": allowed: x, y, z'),
    (lambda s: s.set_axis("y"), r'set_axis\("y"\): 0 goals given'),
    (lambda s: s.set_axis("y", fixed=True, stress=1), r'set_axis\("y"\): 2 goals given'),
    (lambda s: s.set_axis("y", fixed=False), r'set_axis\("y"\).fixed = false'),
    (lambda s: s.set_axis("y", strain_rate="1 MPa"),
     r'set_axis\("y"\).strain_rate = "1 MPa": wrong type or unit; allowed: .*1/s'),
    (lambda s: s.set_axis("y", speed=1), r'set_axis\("y"\).speed = 1: unknown key'),
    (lambda s: s.set_axis("y", strain_rate=1, stress_rate="200 GPa/s"),
     r'set_axis\("y"\).stress_rate = "200 GPa/s": allowed: only with stress'),
    (lambda s: s.set_body("y_hi", strain_rate=1), r'set_body\("y_hi"\).strain_rate = 1: unknown'),
    (lambda s: s.set_body(6, fixed=True), "set_body body = 6: allowed: x_lo, x_hi, y_lo, y_hi, "
                                          "z_lo, z_hi or 0 .. 5"),
    (lambda s: s.set_body(True, fixed=True), "set_body body = True: allowed: x_lo, x"),
    (lambda s: s.set_body(2**40, fixed=True), "set_body body = 1099511627776: allowed: x_lo"),
    (lambda s: s.set_body(-1, fixed=True), "set_body body = -1: allowed: x_lo"),
    (lambda s: s.set_body("x-", fixed=True), "set_body body = 'x-': allowed: x_lo"),
    (lambda s: s.step(-1), "step n = -1"),
    (lambda s: s.run(10, every=0), "run every = 0"),
    (lambda s: s.set_velocities(np.zeros((3, 3))), r"set_velocities: an array of shape \(300, 3\)"),
    (lambda s: s.snapshot("out", slice_axis="w"), 'snapshot.slice_axis = "w"'),
])
def test_bad_controls_are_config_errors(tiny_sim, call, message):
    with pytest.raises(demcrete.ConfigError, match=message):
        call(tiny_sim)


def test_interactions_agree_with_the_measure(tiny_sim):
    links = tiny_sim.links()
    assert len(links["a"]) == tiny_sim.n_links == tiny_sim.initial_links
    assert np.allclose(links["strain"], 0, atol=1e-15)  # D = D_eq at the start
    tiny_sim.set_axis("lateral", removed=True)
    tiny_sim.set_axis("axial", strain_rate=20.0)  # past the peak: links break
    tiny_sim.run(20000, every=500, callback=lambda s: s.broken_links > 20)
    links, contacts = tiny_sim.links(), tiny_sim.contacts()
    m = tiny_sim.measure()
    assert m["n_broken"] == tiny_sim.broken_links > 0
    counts = np.bincount(links["state"], minlength=7) + np.bincount(contacts["state"],
                                                                    minlength=7)
    for code, state in enumerate(demcrete.STATES):
        if state != "broken":
            assert counts[code] == m["n_" + state.replace("-", "_")], state
    # a broken link is listed (as a contact) while its spheres touch, then as broken
    assert np.all(links["broken"][links["state"] == demcrete.STATES.index("broken")])
    assert np.allclose(np.linalg.norm(links["normal"], axis=1), 1)
    assert links["a"].max() < 300 and contacts["b"].max() < 300 and not contacts["broken"].any()
    assert np.all(links["strain"][links["state"] == demcrete.STATES.index("tension")] < 0)
    assert len(contacts["a"]) == tiny_sim.n_contacts


def test_snapshots_as_a_run_writes_them(tiny_sim, tmp_path):
    tiny_sim.snapshot(tmp_path)
    tiny_sim.step(10)
    tiny_sim.snapshot(tmp_path)
    files = sorted(p.name for p in (tmp_path / "snapshots").iterdir())
    bodies = sorted(f"body{n}_{step:09d}.vtp" for n in range(6) for step in (0, 10))
    assert files == bodies + ["interactions_000000000.vtp", "interactions_000000010.vtp",
                              "spheres_000000000.vtp", "spheres_000000010.vtp"]
    assert (tmp_path / "spheres.pvd").read_text().count("<DataSet") == 2
    assert (tmp_path / "bodies.pvd").read_text().count("<DataSet") == 12  # a part per body
    # again at the same step: it replaces that step's snapshot, listed once
    spheres = tmp_path / "snapshots" / "spheres_000000010.vtp"
    before = spheres.read_bytes()
    tiny_sim.set_velocities(np.ones((len(tiny_sim), 3)))
    tiny_sim.snapshot(tmp_path)
    for name in ("spheres.pvd", "interactions.pvd"):
        text = (tmp_path / name).read_text()
        assert text.count("<DataSet") == 2 and text.count("_000000010.vtp") == 1, name
    assert (tmp_path / "bodies.pvd").read_text().count("_000000010.vtp") == 6
    assert len(list((tmp_path / "snapshots").iterdir())) == 16
    assert spheres.read_bytes() != before  # the velocities of now
    tiny_sim.snapshot(tmp_path / "slice", slice_axis="z", slice_thickness="5 mm")
    with pytest.raises(demcrete.ConfigError, match="another slice"):
        tiny_sim.snapshot(tmp_path / "slice", slice_axis="x")


def test_properties(tiny_sim, tiny_sample):
    assert len(tiny_sim) == 300 and tiny_sim.steps == 0 and tiny_sim.time == 0
    # the lab tests' step: time_step_safety 1.6 x the estimate (docs/QUASISTATIC.md)
    assert tiny_sim.dt > 0 and tiny_sim.dt == pytest.approx(1.6 * tiny_sim.critical_dt, rel=1e-12)
    assert tiny_sim.interaction_range == tiny_sample.measure()["interaction_range"]
    gamma = demcrete.Simulation(tiny_sample, demcrete.Material(interaction_range=1.7))
    assert gamma.interaction_range == 1.7 and gamma.n_links > tiny_sim.n_links
    assert "300 spheres" in repr(tiny_sim)


TINY_CYLINDER = {"shape": "cylinder", "diameter": "20 mm", "height": "40 mm",
                 "n_particles": 240, "compacity": 0.55, "seed": 2}


def test_a_membrane_from_python_gives_the_configs_bits():
    """[specimen] confinement = "membrane": the membrane in place of the cylinder's wall,
    its fluid pressure the lateral goal, to the bits of the same path from a config."""
    final, rate = 5e6, 400e9
    goal = {"stress": final, "stress_rate": rate}
    config = path({"name": "ramp", "axial": goal, "lateral": goal, "until": {"steps": 300}})
    config["pack"] = TINY_CYLINDER
    config["specimen"] = {"confinement": "membrane"}
    result = demcrete.run_test(config)
    sim = demcrete.Simulation(demcrete.pack(TINY_CYLINDER), specimen={"confinement": "membrane"})
    assert [b["name"] for b in sim.bodies()] == ["y_lo", "y_hi", "membrane"]
    target = sim.measure()["s1"]
    for _ in range(300):
        ahead = min(final, target + rate * 1.0 * sim.dt)
        moving = (ahead - target) / sim.dt
        target = ahead
        sim.set_axis("axial", stress=target, stress_rate=moving)
        sim.set_axis("lateral", stress=target, stress_rate=moving)
        sim.step()
    assert sim.state_hash() == result.summary["state_hash"]
    assert sim.measure()["s2"] == result.curve["s2"][-1] > 1e6
    # a rigid wall is another specimen: other bits
    rigid = demcrete.Simulation(demcrete.pack(TINY_CYLINDER))
    assert [b["name"] for b in rigid.bodies()] == ["y_lo", "y_hi", "wall"]
    with pytest.raises(demcrete.ConfigError, match="specimen.confinement = .solid."):
        demcrete.Simulation(demcrete.pack(TINY_CYLINDER), specimen={"confinement": "solid"})
    with pytest.raises(demcrete.ConfigError, match="pressure = -1.*allowed: a pressure >= 0"):
        demcrete.Simulation(demcrete.pack(TINY_CYLINDER), specimen={"confinement": "membrane"},
                            pressure=-1.0)
    with pytest.raises(demcrete.ConfigError, match="pressure = 5000000.*without a membrane"):
        demcrete.Simulation(demcrete.pack(TINY_CYLINDER), pressure=5e6)
    with pytest.raises(demcrete.ConfigError, match="plates = False"):
        demcrete.Simulation(demcrete.pack(TINY_CYLINDER), specimen={"confinement": "membrane"},
                            plates=False)
