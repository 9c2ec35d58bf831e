#pragma once
// The module's exceptions: demcrete.ConfigError (a ValueError: a bad config, unit or sample
// file, with the CLI's one-line message) and demcrete.SimulationError (a RuntimeError: a
// failure while making a sample or running), translated from the library's C++ exceptions.
// An exception raised in Python (a callback's, a KeyboardInterrupt) passes through C++
// unchanged.
#include <pybind11/pybind11.h>

namespace demcrete::python {

namespace py = pybind11;

void addErrors(py::module_& m);

// raises what a signal handler raised since the last check (Ctrl-C: KeyboardInterrupt);
// call with the GIL held
void checkSignals();

}  // namespace demcrete::python
