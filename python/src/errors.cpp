#include "errors.hpp"

#include <new>

#include "launch/launcher.hpp"
#include "setup/config_reader.hpp"
#include "setup/sample_file.hpp"

namespace demcrete::python {

namespace {

// created once and kept for the interpreter's life
PyObject* configError = nullptr;
PyObject* simulationError = nullptr;

}  // namespace

void addErrors(py::module_& m) {
  configError = PyErr_NewExceptionWithDoc(
      "demcrete.ConfigError",
      "A bad config, unit or sample file: the one-line message of the command line, naming the "
      "key, the value and what is allowed.",
      PyExc_ValueError, nullptr);
  simulationError = PyErr_NewExceptionWithDoc(
      "demcrete.SimulationError", "A failure while making a sample or running a simulation.",
      PyExc_RuntimeError, nullptr);
  if (!configError || !simulationError) throw py::error_already_set();
  m.add_object("ConfigError", py::handle(configError));
  m.add_object("SimulationError", py::handle(simulationError));

  // (a Python exception crossing C++, py::error_already_set, is restored by pybind11 before
  // any translator is asked)
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const py::builtin_exception&) {
      throw;  // pybind11's own (argument casts)
    } catch (const std::bad_alloc&) {
      throw;  // MemoryError
    } catch (const ConfigError& e) {
      PyErr_SetString(configError, e.what());
    } catch (const SampleFileError& e) {
      PyErr_SetString(configError, e.what());
    } catch (const Interrupted& e) {  // Slurm jobs cancelled on a signal
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    } catch (const std::exception& e) {
      PyErr_SetString(simulationError, e.what());
    }
  });
}

void checkSignals() {
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

}  // namespace demcrete::python
