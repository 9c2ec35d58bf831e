// The demcrete Python module (docs/PYTHON.md): the library's commands as calls, the time
// loop under Python's control, the state as numpy arrays. A thin front end: it translates
// arguments, calls the library (src/) and converts what it returns.
#include <stdlib.h>

#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "errors.hpp"

PYBIND11_MODULE(_demcrete, m) {
  namespace py = pybind11;
  // campaigns and calibrations run `demcrete run` processes: the binary built beside the
  // module, unless the environment names another (here /proc/self/exe is the interpreter)
  setenv("DEMCRETE_PROGRAM", DEMCRETE_PROGRAM_PATH, 0);
  m.attr("program") = py::str(getenv("DEMCRETE_PROGRAM"));
  demcrete::python::addErrors(m);
  demcrete::python::addSamples(m);
  demcrete::python::addCommands(m);
  demcrete::python::addSimulation(m);
}
