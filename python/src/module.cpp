// The demcrete Python module (docs/PYTHON.md): the library's commands as calls, the time
// loop under Python's control, the state as numpy arrays. A thin front end: it translates
// arguments, calls the library (src/) and converts what it returns.
#include <stdexcept>

#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "config_table.hpp"
#include "core/build_info.hpp"
#include "errors.hpp"
#include "launch/child_runs.hpp"
#include "launch/installed_files.hpp"
#include "protocol/run_outputs.hpp"

PYBIND11_MODULE(_demcrete, m) {
  namespace py = pybind11;
  // the module's own file, found now: the interpreter may name it relative to the current
  // folder, which a script may change later (launch/installed_files.hpp)
  demcrete::codeFile();
  // campaigns and calibrations run `demcrete run` processes: $DEMCRETE_PROGRAM, else the
  // binary installed or built beside the module; None if none
  try {
    m.attr("program") = py::str(demcrete::demcreteProgram());
  } catch (const std::runtime_error&) {
    m.attr("program") = py::none();
  }
  // the build record of summary.json's "build" (core/build_info.hpp)
  m.attr("build") = demcrete::python::objectOf(demcrete::buildJson());
  m.attr("__version__") = py::str(demcrete::buildInfo().version);
  demcrete::python::addErrors(m);
  demcrete::python::addSamples(m);
  demcrete::python::addCommands(m);
  demcrete::python::addSimulation(m);
}
