"""Shared fixtures of the Python module's tests: the built demcrete binary, the source
tree, a tiny 300-sphere sample (the command-line tests' tiny_pack) and its Simulation."""
import os
import pathlib
import subprocess

import pytest

import demcrete

SOURCE = pathlib.Path(os.environ.get("DEMCRETE_SOURCE", pathlib.Path(__file__).parents[2]))
BINARY = os.environ.get("DEMCRETE_BINARY", demcrete.program)

# the [pack] table of tests/regression/common.sh's tiny_pack
TINY_PACK = {"n_particles": 300, "box": ["20 mm", "40 mm", "20 mm"], "compacity": 0.55,
             "seed": 2}
TINY_PACK_TOML = ('[pack]\nn_particles = 300\nbox = ["20 mm", "40 mm", "20 mm"]\n'
                  'compacity = 0.55\nseed = 2\n')


def cli(*args, check=True):
    """the demcrete binary with arguments: its CompletedProcess (text)"""
    r = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True,
                       env={**os.environ, "OMP_NUM_THREADS": "1"})
    if check and r.returncode != 0:
        raise AssertionError(f"demcrete {' '.join(map(str, args))}: {r.returncode}\n{r.stderr}")
    return r


@pytest.fixture(scope="session")
def tiny_sample():
    return demcrete.pack(TINY_PACK)


@pytest.fixture
def tiny_sim(tiny_sample):
    return demcrete.Simulation(tiny_sample)
