#pragma once
// PySimulation: a Simulation under Python's control (demcrete.Simulation). It builds the
// simulation as a lab test does (protocol/lab_test.cpp: gamma solved for the mean link count
// unless the material gives it, six plates at the sample's box, the [simulation] settings),
// steps it in chunks with the GIL released, checks for Ctrl-C between chunks, sets plate
// controls from goals through the runner's own helper (boundary/axis_control.hpp), and
// measures the macroscopic state from a reference taken at the start, as the runner does.
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "protocol/macro_state.hpp"
#include "protocol/snapshots.hpp"
#include "sim/simulation.hpp"

namespace demcrete::python {

namespace py = pybind11;

class PySimulation {
 public:
  // `settings`: a dict of [simulation] keys (or None); `meanLinks`: what gamma is solved for
  // when the material does not give it; `plates`: the specimen's bodies (a box's six plates,
  // a cylinder's platens and wall); `specimen`: a dict of [specimen] keys (or None: rigid),
  // whose membrane replaces a cylinder's wall, its default stiffness taken at `pressure` [Pa]
  PySimulation(const PySample& sample, const PyMaterial& material, py::handle settings,
               double meanLinks, bool plates, py::handle specimen = py::none(),
               double pressure = 0);

  // the simulation, for any call: refused while another Python thread steps it (the
  // stepping thread's own callbacks may use it)
  Simulation& sim();
  const Simulation& sim() const;

  // n steps in chunks of at most `chunk` wall time with the GIL released; raises what a
  // signal handler raised between chunks (the simulation stays between two steps), and
  // BlowUpError when the runner's blow-up guard (sim/motion_check.hpp) finds one
  void step(std::int64_t n);

  // `steps` steps, calling callback(self) every `every` (default: record_interval) of them;
  // stops early when the callback returns True; returns the steps done
  std::int64_t run(py::object self, std::int64_t steps, std::optional<std::int64_t> every,
                   py::object callback);

  // controls: an axis ("x", "y", "z", "axial", "lateral") or a body (its name, "x_lo" ...
  // "z_hi" for the box's planes, or its index) and one goal among fixed, removed,
  // strain_rate (axes only), velocity, stress
  void setAxis(const std::string& axis, const py::kwargs& goal);
  void setBody(py::handle body, const py::kwargs& goal);

  // the macroscopic state: curve.csv's columns (but stage and rate_factor)
  py::dict measure();
  py::list bodies();
  void snapshot(py::handle out, py::object sliceAxis, py::object slicePosition,
                py::object sliceThickness);
  // a read-only view of the sample-order radii, made once: no copy, and no way to write
  py::object radii() const {
    sim();
    return radii_.attr("view")();
  }
  double interactionRange() const { return gamma_; }
  std::int64_t recordInterval() const { return recordInterval_; }

 private:
  // the reference strains are measured from; taken again while no step has run, so that
  // removed plates count as the runner counts them
  const MacroReference& reference();
  void controlsChanged();
  int axisLength0Index(int axis) const;
  void requirePlates(const char* what) const;
  // step's loop, for step and run (which hold the simulation for the whole call)
  void stepChunks(Simulation& s, std::int64_t n);

  std::unique_ptr<Simulation> sim_;
  std::optional<MacroReference> ref_;
  double interiorMargin_ = 0;  // [m]
  std::int64_t recordInterval_ = 100;
  double gamma_ = 0;
  py::object radii_;
  Box box_;  // the sample's
  // the snapshots written to each folder, whose .pvd collections list them
  struct SnapshotSeries {
    SliceSettings slice;
    Snapshots snapshots;
    std::int64_t lastStep = -1;  // the step of the last snapshot there
  };
  std::map<std::string, SnapshotSeries> snapshots_;
  // the thread inside a step or run call (none: std::thread::id()); read and written with
  // the GIL held
  std::thread::id stepper_;
  std::chrono::steady_clock::duration chunk_ = std::chrono::milliseconds(50);
};

}  // namespace demcrete::python
