// demcrete.Simulation: the time loop under Python's control (py_simulation.hpp), its
// sphere arrays (sample-order copies, storage-order views) and interaction lists.
#include <stdexcept>
#include <typeinfo>
#include <utility>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "py_simulation.hpp"
#include "setup/config_reader.hpp"
#include "sim/state_hash.hpp"

namespace demcrete::python {

namespace {

// Simulation.__new__ alone makes an instance whose __init__ never ran: pybind11 then passes
// a pointer to raw memory (allocated on first use), which is never a registered instance
PySimulation& live(PySimulation* s) {
  static const py::detail::type_info* type = py::detail::get_type_info(typeid(PySimulation));
  if (!s || !py::detail::get_object_handle(s, type))
    throw std::runtime_error("Simulation: not initialised (its __init__ was not called)");
  return *s;
}

// a member function as a method, through live()
template <class R, class... A>
auto method(R (PySimulation::*f)(A...)) {
  return [f](PySimulation* s, A... a) -> R { return (live(s).*f)(std::forward<A>(a)...); };
}
template <class R>
auto method(R (PySimulation::*f)() const) {
  return [f](PySimulation* s) -> R { return (live(s).*f)(); };
}

// the storage-order views of a Simulation (Simulation.stored); holds the Simulation
struct StoredArrays {
  py::object owner;
  const Particles& particles() const { return live(owner.cast<PySimulation*>()).sim().particles; }
};

// a sample-order array: (n, 3) from the sphere array, in sample order
template <class Field>
auto sampleOrderProperty(Field field) {
  return [field](PySimulation* s) {
    const Particles& p = live(s).sim().particles;
    return sampleOrder(p.*field, p.sampleIndex);
  };
}

template <class Field>
auto storedProperty(Field field) {
  return [field](const StoredArrays& a) { return viewOf(a.particles().*field, a.owner); };
}

// sample-order values (n, 3) into a sphere array
void setSampleOrder(PySimulation* s, std::vector<Vec3> Particles::*field,
                    const py::array_t<double, py::array::c_style | py::array::forcecast>& values,
                    const char* what) {
  Particles& p = live(s).sim().particles;
  if (values.ndim() != 2 || values.shape(0) != py::ssize_t(p.size()) || values.shape(1) != 3)
    throw ConfigError(fmt::format("{}: an array of shape ({}, 3) is needed, not {}", what, p.size(),
                                  py::repr(values.attr("shape")).cast<std::string>()));
  const auto v = values.unchecked<2>();
  std::vector<Vec3>& out = p.*field;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const py::ssize_t i = p.sampleIndex[k];
    out[k] = {v(i, 0), v(i, 1), v(i, 2)};
  }
}

}  // namespace

void addSimulation(py::module_& m) {
  py::class_<StoredArrays>(m, "StoredArrays", R"(The sphere arrays in storage order, as views.

Read-only numpy views without a copy, valid as long as they live (each keeps its
Simulation alive) and updated in place by every step. Row k is sphere sample_index[k] of
the sample (the spheres are stored in Morton order).)")
      .def_property_readonly("positions", storedProperty(&Particles::position), "(n, 3) [m]")
      .def_property_readonly("velocities", storedProperty(&Particles::velocity),
                             "(n, 3) [m/s], at the last half step (leapfrog)")
      .def_property_readonly("spins", storedProperty(&Particles::spin), "(n, 3) [rad/s]")
      .def_property_readonly("forces", storedProperty(&Particles::force),
                             "(n, 3) [N], of the last step")
      .def_property_readonly("torques", storedProperty(&Particles::torque), "(n, 3) [N m]")
      .def_property_readonly("radii", storedProperty(&Particles::radius), "(n,) [m]")
      .def_property_readonly("masses", storedProperty(&Particles::mass),
                             "(n,) [kg], density scaling included")
      .def_property_readonly("sample_index", storedProperty(&Particles::sampleIndex),
                             "(n,) uint32: the sample index of each stored sphere");

  py::class_<PySimulation>(m, "Simulation", R"(The time loop under Python's control.

Simulation(sample, material=None, settings=None, *, mean_links=12, plates=True,
specimen=None, pressure=0): built as `demcrete run` builds a lab test: gamma solved for
mean_links unless the material gives interaction_range, the specimen's bodies (a box's six
plates at its faces, a cylinder's platens and wall; fixed until controlled), `specimen` the
[specimen] table (confinement = "membrane": the membrane in place of a cylinder's wall, its
default stiffness taken at `pressure` [Pa], the test's confinement), and
`settings` the [simulation] table (time_step_safety 1.6, skin 0.2, density_scaling, servo_gain,
servo_max_speed, interior_margin; record_interval: run's default `every`). The same
controls and steps as a loading path give the same bits as `demcrete run`.)")
      .def(py::init([](const PySample& sample, py::handle material, py::handle settings,
                       double meanLinks, bool plates, py::handle specimen, double pressure) {
             return std::make_unique<PySimulation>(sample, materialOf(material), settings,
                                                   meanLinks, plates, specimen, pressure);
           }),
           py::arg("sample"), py::arg("material") = py::none(), py::arg("settings") = py::none(),
           py::kw_only(), py::arg("mean_links") = 12.0, py::arg("plates") = true,
           py::arg("specimen") = py::none(), py::arg("pressure") = 0.0)
      .def("step", method(&PySimulation::step), py::arg("n") = 1,
           "n steps, with the GIL released; Ctrl-C raises KeyboardInterrupt between two steps "
           "(within 50 ms) and leaves the simulation usable")
      .def(
          "run",
          [](py::object self, std::int64_t steps, std::optional<std::int64_t> every,
             py::object callback) {
            return live(self.cast<PySimulation*>()).run(self, steps, every, callback);
          },
          py::arg("steps"), py::arg("every") = py::none(), py::arg("callback") = py::none(),
          "steps steps, calling callback(sim) every `every` of them (default: the settings' "
          "record_interval); a callback that returns a true value stops the run; its exceptions "
          "propagate unchanged, between two steps. Returns the steps done.")
      .def(
          "set_axis", method(&PySimulation::setAxis), py::arg("axis"),
          R"(The bodies an axis's goal drives (the two plates normal to it): set_axis(axis, *, GOAL=value).

axis: "x", "y", "z", "axial" (y) or "lateral" (x and z). GOAL, one of: fixed=True,
removed=True (no contact with spheres), strain_rate=R (each plate moves inward at
0.5 R L0, L0 the plate distance at the start: compression positive, [1/s]),
velocity=V (each plate inward at V [m/s]), stress=S (a stress servo on each plate
aiming at S [Pa], compression positive; with stress_rate=R [Pa/s] when S moves at R now,
fed forward by the servo). Values: numbers in SI units or strings with a unit ("50 MPa",
"1 1/s"). The controls stay until changed, stress_rate too.)")
      .def("set_body", method(&PySimulation::setBody), py::arg("body"),
           R"(One body: set_body(body, *, GOAL=value): body its name ("x_lo", "x_hi", "y_lo",
"y_hi", "z_lo", "z_hi" for the box's plates) or its index; GOAL fixed=True, removed=True,
velocity=V (inward) or stress=S (with stress_rate=R, as for set_axis).)")
      .def("measure", method(&PySimulation::measure),
           "the macroscopic state as a dict: curve.csv's columns (step, time, eps1..3, ev, "
           "ev_sum, s1..3, p, q, eps1_in..3_in, ev_in, the state counts n_*, n_broken, "
           "unbalanced, each body's position, velocity, force, torque and normal force), "
           "strains from the start")
      .def("bodies", method(&PySimulation::bodies),
           "each body's name, shape, position, normal, radius, velocities, force, torque, "
           "normal force, stress and area (driven bodies), stiffness, active flag and control "
           "(mode, target), as a list of dicts")
      .def(
          "state_hash",
          [](PySimulation* s) { return fmt::format("{:016x}", stateHash(live(s).sim())); },
          "the hash of the whole state of the time loop (summary.json's state_hash)")
      .def("snapshot", method(&PySimulation::snapshot), py::arg("out"), py::kw_only(),
           py::arg("slice_axis") = py::none(), py::arg("slice_position") = py::none(),
           py::arg("slice_thickness") = py::none(),
           "ParaView files of this step in OUT (snapshots/spheres_STEP.vtp, "
           "interactions_STEP.vtp, spheres.pvd, interactions.pvd), as a run writes them")
      .def(
          "links", [](PySimulation* s) { return linkArrays(live(s).sim()); },
          "the links as a dict of new arrays: a, b (sample indices), state (a code: "
          "demcrete.STATES[code]), broken, normal_force [N], shear_force [N], strain "
          "((D_eq - D) / D_eq), normal (unit, a to b). Links broken and compacted away (once "
          "their spheres parted) are no longer listed: broken_links counts them")
      .def(
          "contacts", [](PySimulation* s) { return contactArrays(live(s).sim()); },
          "the contact candidates, as links(); strain (R_a + R_b - D) / (R_a + R_b), state "
          "none while apart")
      .def(
          "set_velocities",
          [](PySimulation* s,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& v) {
            setSampleOrder(s, &Particles::velocity, v, "set_velocities");
          },
          py::arg("velocities"), "(n, 3) sphere velocities [m/s], in sample order")
      .def(
          "set_spins",
          [](PySimulation* s,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& v) {
            setSampleOrder(s, &Particles::spin, v, "set_spins");
          },
          py::arg("spins"), "(n, 3) angular velocities [rad/s], in sample order")
      .def_property_readonly("positions", sampleOrderProperty(&Particles::position),
                             "(n, 3) [m] in sample order: a read-only copy")
      .def_property_readonly("velocities", sampleOrderProperty(&Particles::velocity),
                             "(n, 3) [m/s] in sample order: a read-only copy")
      .def_property_readonly("spins", sampleOrderProperty(&Particles::spin),
                             "(n, 3) [rad/s] in sample order: a read-only copy")
      .def_property_readonly("forces", sampleOrderProperty(&Particles::force),
                             "(n, 3) [N] in sample order: a read-only copy")
      .def_property_readonly("torques", sampleOrderProperty(&Particles::torque),
                             "(n, 3) [N m] in sample order: a read-only copy")
      .def_property_readonly("radii", method(&PySimulation::radii),
                             "(n,) [m] in sample order: read-only, made once")
      .def_property_readonly(
          "stored", [](py::object self) { return StoredArrays{self}; },
          "the sphere arrays in storage order as read-only views (StoredArrays)")
      .def_property_readonly("steps", [](PySimulation* s) { return live(s).sim().steps(); })
      .def_property_readonly(
          "time", [](PySimulation* s) { return live(s).sim().time(); }, "[s]")
      .def_property_readonly(
          "dt", [](PySimulation* s) { return live(s).sim().timeStep(); }, "the time step [s]")
      .def_property_readonly("critical_dt",
                             [](PySimulation* s) { return live(s).sim().criticalTimeStep(); })
      .def_property_readonly("interaction_range", method(&PySimulation::interactionRange), "gamma")
      .def_property_readonly(
          "n_links", [](PySimulation* s) { return live(s).sim().links.size(); },
          "links listed now (intact and broken ones not yet compacted)")
      .def_property_readonly("initial_links",
                             [](PySimulation* s) { return live(s).sim().initialLinks(); })
      .def_property_readonly(
          "broken_links", [](PySimulation* s) { return live(s).sim().brokenLinks(); },
          "links broken so far, compacted ones included")
      .def_property_readonly("n_contacts",
                             [](PySimulation* s) { return live(s).sim().contacts.size(); })
      .def("__len__", [](PySimulation* s) { return live(s).sim().particles.size(); })
      .def("__repr__", [](PySimulation* s) {
        const Simulation& sim = live(s).sim();
        return fmt::format("demcrete.Simulation({} spheres, {} links, step {}, dt {:.4g} s)",
                           sim.particles.size(), sim.links.size(), sim.steps(), sim.timeStep());
      });

  py::tuple states(allInteractionStates.size());
  for (std::size_t i = 0; i < allInteractionStates.size(); ++i)
    states[i] = std::string(name(allInteractionStates[i]));
  m.attr("STATES") = states;
  m.attr("PLATES") = py::make_tuple(boxPlaneNames[0], boxPlaneNames[1], boxPlaneNames[2],
                                    boxPlaneNames[3], boxPlaneNames[4], boxPlaneNames[5]);
}

}  // namespace demcrete::python
