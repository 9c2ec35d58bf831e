"""Sphere arrays: storage-order views share the simulation's memory (no copy), follow its
steps, cannot be written or made writeable, and keep it alive; sample-order arrays are
read-only copies that agree with the views through sample_index."""
import gc
import weakref

import numpy as np
import pytest

import demcrete

FIELDS = ("positions", "velocities", "spins", "forces", "torques")


def shake(sim, steps=20):
    """random sphere velocities, then steps: everything moves, links load"""
    sim.set_velocities(np.random.default_rng(1).normal(0, 0.01, (len(sim), 3)))
    sim.step(steps)


def test_views_are_the_simulations_memory(tiny_sim):
    a, b = tiny_sim.stored.positions, tiny_sim.stored.positions
    assert a.shape == (300, 3) and a.dtype == np.float64
    assert a.ctypes.data == b.ctypes.data and np.shares_memory(a, b)
    assert not a.flags.owndata
    before = a.copy()
    shake(tiny_sim)
    assert not np.array_equal(a, before)  # the same memory, moved by the steps
    assert np.array_equal(a, tiny_sim.stored.positions)
    for name in FIELDS + ("radii", "masses", "sample_index"):
        view = getattr(tiny_sim.stored, name)
        assert view.ctypes.data == getattr(tiny_sim.stored, name).ctypes.data, name
        assert not view.flags.writeable and not view.flags.owndata, name
    assert tiny_sim.stored.sample_index.dtype == np.uint32


def test_sample_order_copies_agree_with_the_views(tiny_sim, tiny_sample):
    assert np.array_equal(tiny_sim.positions, tiny_sample.positions)  # step 0: the sample
    shake(tiny_sim)
    order = tiny_sim.stored.sample_index
    assert sorted(order) == list(range(300)) and not np.array_equal(order, np.arange(300))
    for name in FIELDS:
        copy, view = getattr(tiny_sim, name), getattr(tiny_sim.stored, name)
        assert not np.shares_memory(copy, view), name
        assert np.array_equal(copy[order], view), name
        assert not copy.flags.writeable, name
    assert np.array_equal(tiny_sim.radii, tiny_sample.radii)
    assert np.abs(tiny_sim.forces).sum() > 0


@pytest.mark.parametrize("get", [
    lambda sim, sample: sim.stored.positions,
    lambda sim, sample: sim.stored.radii,
    lambda sim, sample: sim.radii,
    lambda sim, sample: sample.positions,
    lambda sim, sample: sample.radii,
])
def test_views_refuse_writes(tiny_sim, tiny_sample, get):
    array = get(tiny_sim, tiny_sample)
    with pytest.raises(ValueError, match="read-only"):
        array[0] = 1.0
    with pytest.raises(ValueError):
        np.add(array, 1, out=array)
    with pytest.raises(ValueError):  # and cannot be made writeable
        array.setflags(write=True)


def test_no_base_of_the_radii_can_be_made_writeable(tiny_sim):
    array, arrays = tiny_sim.radii, 0
    while isinstance(array, np.ndarray):
        with pytest.raises(ValueError):
            array.setflags(write=True)
        array, arrays = array.base, arrays + 1
    assert arrays >= 2 and array is not None  # the view, its array, and what owns the values


def test_copies_refuse_writes_and_are_only_copies(tiny_sim):
    for name in FIELDS:
        copy = getattr(tiny_sim, name)
        with pytest.raises(ValueError, match="read-only"):
            copy[0] = 1.0
        copy.setflags(write=True)  # the caller's own array: writeable if asked for
        copy[0] = 1.0
        assert getattr(tiny_sim, name)[0, 0] != 1.0, name


def test_a_view_keeps_its_simulation_alive(tiny_sample):
    sim = demcrete.Simulation(tiny_sample)
    alive = weakref.ref(sim)
    sim.step(5)
    view = sim.stored.positions
    expected = view.copy()
    del sim
    gc.collect()
    assert alive() is not None  # held by the view
    assert np.array_equal(view, expected)
    del view
    gc.collect()
    assert alive() is None  # and freed with it


def test_a_sample_view_keeps_its_sample_alive():
    view = demcrete.pack(n_particles=50, box=["10 mm", "10 mm", "10 mm"],
                         compacity=0.3).positions
    gc.collect()
    assert view.shape == (50, 3) and np.all((view > 0) & (view < 0.01))
