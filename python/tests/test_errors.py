"""Failures: a callback's exception propagates unchanged and stops the run between two
steps; Ctrl-C (SIGINT to this process, from a timer thread) interrupts a long run or step
with KeyboardInterrupt and leaves the simulation usable; failures in C++ are
SimulationErrors; a second thread cannot step a simulation that is stepping."""
import os
import signal
import threading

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
