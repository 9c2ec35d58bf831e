"""Failures: a callback's exception propagates unchanged and stops the run between two
steps; Ctrl-C (SIGINT to this process, from a timer thread) interrupts a long run or step
with KeyboardInterrupt and leaves the simulation usable; failures in C++ are
SimulationErrors; a second thread cannot step a simulation that is stepping."""
import os
import signal
import threading
import time

import numpy as np
import pytest

import demcrete
from conftest import TINY_PACK


class Raised(Exception):
    pass


def test_a_callbacks_exception_propagates_unchanged(tiny_sim):
    raised = Raised("from the callback")
    calls = []

    def callback(sim):
        calls.append(sim.steps)
        if len(calls) == 3:
            raise raised

    with pytest.raises(Raised) as e:
        tiny_sim.run(10_000, every=100, callback=callback)
    assert e.value is raised
    assert calls == [100, 200, 300] and tiny_sim.steps == 300  # stopped there, cleanly
    tiny_sim.step(7)
    assert tiny_sim.steps == 307 and tiny_sim.measure()["step"] == 307


def test_a_callback_that_returns_true_stops_the_run(tiny_sim):
    assert tiny_sim.run(1000, every=100, callback=lambda s: s.steps >= 300) == 300
    assert tiny_sim.run(250, every=100) == 250 and tiny_sim.steps == 550
    assert tiny_sim.run(250) == 250  # every: the settings' record_interval


def test_any_true_value_stops_the_run(tiny_sim):
    # a numpy bool (a comparison of numpy values), or any other true value
    assert tiny_sim.run(1000, every=100, callback=lambda s: np.bool_(s.steps >= 200)) == 200
    assert tiny_sim.run(1000, every=100, callback=lambda s: [s.steps]) == 100
    # None and false values go on; a value without a truth raises its own error
    assert tiny_sim.run(300, every=100, callback=lambda s: np.float64(0)) == 300
    with pytest.raises(ValueError, match="truth value"):
        tiny_sim.run(300, every=100, callback=lambda s: np.zeros(2))
    assert tiny_sim.steps == 700


def test_a_blow_up_in_step_is_a_simulation_error(tiny_sim):
    velocities = np.zeros((len(tiny_sim), 3))
    velocities[7] = [0, 1e7, 0]  # a sphere far faster than a step may move it, or links hold
    tiny_sim.set_velocities(velocities)
    with pytest.raises(demcrete.SimulationError, match="blow-up at step 200: sphere"):
        tiny_sim.step(1000)
    assert tiny_sim.steps == 200  # where the runner's guard looks


def interrupt_soon(delay=0.5):
    timer = threading.Timer(delay, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    return timer


@pytest.mark.parametrize("long_call", [
    lambda sim: sim.run(10**6, every=1000, callback=lambda s: None),
    lambda sim: sim.step(10**6),
])
def test_ctrl_c_interrupts_a_long_run_and_leaves_it_usable(tiny_sim, long_call):
    tiny_sim.set_axis("axial", strain_rate=1.0)
    timer = interrupt_soon()
    with pytest.raises(KeyboardInterrupt):
        long_call(tiny_sim)
    timer.join()
    done = tiny_sim.steps
    assert 0 < done < 10**6
    state = tiny_sim.state_hash()
    tiny_sim.step(3)
    assert tiny_sim.steps == done + 3 and tiny_sim.state_hash() != state
    assert tiny_sim.measure()["step"] == done + 3


def test_ctrl_c_interrupts_run_test():
    timer = interrupt_soon(0.3)
    with pytest.raises(KeyboardInterrupt):
        demcrete.run_test({"pack": TINY_PACK, "protocol": {"type": "hydrostatic"}})
    timer.join()


def test_failures_in_cpp_are_simulation_errors(tmp_path):
    (tmp_path / "apart.txt").write_text("0.001 0.001 0.001 0.001\n0.009 0.009 0.009 0.001\n")
    apart = demcrete.Sample.from_text(tmp_path / "apart.txt", box=[0.01, 0.01, 0.01])
    with pytest.raises(demcrete.SimulationError, match="no interaction in the sample"):
        demcrete.Simulation(apart, demcrete.Material(interaction_range=1.2))
    with pytest.raises(demcrete.SimulationError, match="jammed"):
        demcrete.pack(n_particles=300, box=["20 mm", "40 mm", "20 mm"], compacity=0.64)


def test_another_thread_cannot_step_it_meanwhile(tiny_sim):
    worker = threading.Thread(target=tiny_sim.step, args=(20_000,))
    worker.start()
    refused = None
    while worker.is_alive() and refused is None:
        try:
            tiny_sim.measure()
        except RuntimeError as e:
            refused = e
    worker.join()
    assert refused is not None and "stepping in another thread" in str(refused)
    assert tiny_sim.steps == 20_000


def test_another_thread_cannot_step_it_between_chunks(tiny_sim):
    # the stepping thread's callbacks hold the GIL between chunks, and give it up (here in
    # sleep): the simulation stays its own until run returns, and its callbacks may use it
    seen, inside, last = [], threading.Event(), threading.Event()

    def callback(s):
        seen.append(s.measure()["step"])
        inside.set()
        if s.steps == 3000:
            last.set()
        time.sleep(0.002)

    worker = threading.Thread(target=tiny_sim.run, args=(3000,),
                              kwargs={"every": 100, "callback": callback})
    worker.start()
    inside.wait()
    stepped = refused = 0
    while not last.is_set() and worker.is_alive():  # from the first callback to the last
        try:
            tiny_sim.step(1)
            stepped += 1
        except RuntimeError:
            refused += 1
    worker.join()
    assert stepped == 0 and refused > 0
    assert seen == list(range(100, 3001, 100)) and tiny_sim.steps == 3000


def test_an_instance_never_initialised_is_refused():
    sim = demcrete.Simulation.__new__(demcrete.Simulation)
    for call in (lambda: sim.step(1), lambda: sim.run(10), lambda: sim.radii, lambda: sim.steps,
                 lambda: sim.measure(), lambda: sim.stored.positions, lambda: len(sim),
                 lambda: repr(sim), lambda: sim.set_body(0, fixed=True)):
        with pytest.raises(RuntimeError, match="not initialised"):
            call()
