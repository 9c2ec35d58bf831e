#pragma once
// The module's parts, one file per concept: configs (config_table), errors, samples and
// materials (sample_binding), lab tests and the other commands (command_binding), the
// time loop under Python's control (simulation_binding) and its arrays (arrays).
#include <memory>
#include <optional>

#include <pybind11/pybind11.h>
#include <toml++/toml.h>
#include <nlohmann/json.hpp>

#include "model/material.hpp"
#include "model/sample.hpp"

namespace demcrete::python {

namespace py = pybind11;

// a Material with the table it was read from (after `file = ...`), so that a Simulation
// knows whether the config gave gamma (else it is solved for the mean link count)
struct PyMaterial {
  Material material;
  toml::table table;
  bool interactionRangeGiven() const { return table.contains("interaction_range"); }
};

// a Sample, and the report of `demcrete pack` when it was packed
struct PySample {
  Sample sample;
  std::optional<nlohmann::ordered_json> report;
};

// a Material from an argument: a PyMaterial, a dict of [material] keys, or None (Table 1)
PyMaterial materialOf(py::handle material);

void addSamples(py::module_& m);
void addCommands(py::module_& m);
void addSimulation(py::module_& m);

}  // namespace demcrete::python
