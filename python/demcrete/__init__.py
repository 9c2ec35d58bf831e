"""demcrete from Python: the lab tests, campaigns and calibrations of the command line as
calls, and the time loop under your control with the state as numpy arrays
(docs/PYTHON.md).

    import demcrete
    sample = demcrete.pack(n_particles=2000, box=["70 mm", "140 mm", "70 mm"], compacity=0.59)
    sim = demcrete.Simulation(sample)
    sim.set_axis("lateral", fixed=True)
    sim.set_axis("axial", strain_rate="1 1/s")
    sim.run(5000, every=100, callback=lambda s: print(s.measure()["s1"]))
"""
from ._demcrete import (  # noqa: F401
    PLATES,
    STATES,
    ConfigError,
    Material,
    Result,
    Sample,
    Simulation,
    SimulationError,
    StoredArrays,
    __version__,
    build,
    calibrate,
    make_targets,
    pack,
    program,
    run_campaign,
    run_test,
    set_threads,
    threads,
)

__all__ = [
    "ConfigError", "SimulationError", "Material", "Sample", "pack", "Simulation", "StoredArrays",
    "run_test", "Result", "run_campaign", "calibrate", "make_targets", "set_threads", "threads",
    "STATES", "PLATES", "program", "build", "__version__",
]
