#include "py_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <thread>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "arrays.hpp"
#include "boundary/axis_control.hpp"
#include "boundary/servo.hpp"
#include "boundary/specimen_bodies.hpp"
#include "config_table.hpp"
#include "detect/link_detection.hpp"
#include "errors.hpp"
#include "protocol/run_outputs.hpp"
#include "setup/config_reader.hpp"
#include "setup/confinement_config.hpp"
#include "setup/run_config.hpp"
#include "sim/motion_check.hpp"

namespace demcrete::python {

namespace {

using Clock = std::chrono::steady_clock;

// a control's kind and its value (SI), read from the keywords of set_axis / set_body
struct Goal {
  enum class Kind { fixed, removed, strainRate, velocity, stress };
  Kind kind = Kind::fixed;
  double value = 0;
  double rate = 0;  // a stress target's rate, fed forward by the servo [Pa/s]
};

Goal readGoal(const py::kwargs& keys, const std::string& where, bool axis) {
  const toml::table table = tableOf(keys, where);
  TableReader r(table, where);
  std::vector<Goal> goals;
  for (const char* flag : {"fixed", "removed"}) {
    if (!r.has(flag)) continue;
    if (!r.flag(flag, false))
      throw ConfigError(fmt::format("{}.{} = false: allowed: true (or another goal)", where, flag));
    goals.push_back({flag[0] == 'f' ? Goal::Kind::fixed : Goal::Kind::removed, 0});
  }
  if (axis && r.has("strain_rate"))
    goals.push_back(
        {Goal::Kind::strainRate, r.requiredQuantity("strain_rate", Dimension::rate, anyFinite())});
  if (r.has("velocity"))
    goals.push_back(
        {Goal::Kind::velocity, r.requiredQuantity("velocity", Dimension::speed, anyFinite())});
  if (r.has("stress"))
    goals.push_back(
        {Goal::Kind::stress, r.requiredQuantity("stress", Dimension::stress, anyFinite())});
  // how fast the stress target moves now: the servo feeds it forward, as the runner's for a
  // ramp or a ratio (docs/PROTOCOLS.md, "Servo tracking")
  if (r.has("stress_rate")) {
    if (!r.has("stress"))
      throw ConfigError(fmt::format("{} = {}: allowed: only with stress", r.name("stress_rate"),
                                    describe(*table.get("stress_rate"))));
    goals.back().rate = r.requiredQuantity("stress_rate", Dimension::stressRate, anyFinite());
  }
  if (axis)
    r.allow({"fixed", "removed", "strain_rate", "velocity", "stress", "stress_rate"});
  else
    r.allow({"fixed", "removed", "velocity", "stress", "stress_rate"});
  r.finish();
  if (goals.size() != 1)
    throw ConfigError(fmt::format("{}: {} goals given; allowed: exactly one of fixed, removed, {}",
                                  where, goals.size(),
                                  axis ? "strain_rate, velocity, stress" : "velocity, stress"));
  return goals.front();
}

// a body control for a goal other than a strain rate
BodyControl bodyControl(const Goal& g) {
  switch (g.kind) {
    case Goal::Kind::velocity: return {BodyControl::Mode::velocity, g.value};
    case Goal::Kind::stress: return {BodyControl::Mode::stress, g.value, g.rate};
    default: return {BodyControl::Mode::fixed, 0};
  }
}

const char* modeName(BodyControl::Mode m) {
  switch (m) {
    case BodyControl::Mode::fixed: return "fixed";
    case BodyControl::Mode::velocity: return "velocity";
    case BodyControl::Mode::stress: return "stress";
  }
  return "?";
}

// the thread that steps the simulation, for the whole of a step or run call: between its
// chunks (signals, callbacks) it may use the simulation, other threads may not; a call
// nested in a callback gives it back to the outer call when it returns
class Busy {
 public:
  explicit Busy(std::thread::id& owner) : owner_(owner), was_(owner) {
    owner_ = std::this_thread::get_id();
  }
  ~Busy() { owner_ = was_; }
  Busy(const Busy&) = delete;
  Busy& operator=(const Busy&) = delete;

 private:
  std::thread::id& owner_;
  std::thread::id was_;
};

// curve.csv's value as Python: an int for the counts and the step
py::object valueOf(const CurveValue& v) {
  if (v.digits == 0) return py::int_(std::int64_t(v.value));
  return py::float_(v.value);
}

}  // namespace

PySimulation::PySimulation(const PySample& sample, const PyMaterial& material, py::handle settings,
                           double meanLinks, bool plates, py::handle specimen, double pressure) {
  const Sample& s = sample.sample;
  if (s.size() == 0) throw ConfigError("Simulation: the sample has no sphere");
  if (!(meanLinks > 0))
    throw ConfigError(fmt::format("Simulation mean_links = {}: allowed: a number > 0", meanLinks));
  // the settings of a lab test, as [simulation] gives them
  RunConfig c;
  if (!settings.is_none()) readSimulationTable(tableOf(settings, "simulation"), c);
  ConfinementConfig confinement;
  if (!specimen.is_none()) {
    const toml::table t = tableOf(specimen, "specimen");
    confinement = readSpecimenTable(&t);
  }
  if (!std::isfinite(pressure) || pressure < 0)
    throw ConfigError(
        fmt::format("Simulation pressure = {}: allowed: a pressure >= 0 [Pa]", pressure));
  if (pressure != 0 && !confinement.membrane)
    throw ConfigError(
        fmt::format("Simulation pressure = {}: given without a membrane; allowed: with specimen = "
                    "{{\"confinement\": \"membrane\"}} (its default stiffness is taken at it)",
                    pressure));
  if (confinement.membrane && !plates)
    throw ConfigError(
        "Simulation specimen.confinement = \"membrane\" with plates = False; allowed: the "
        "membrane with the specimen's bodies (plates = True)");
  recordInterval_ = c.recordInterval;
  interiorMargin_ = c.interiorMargin * *std::max_element(s.radius.begin(), s.radius.end());
  Material m = material.material;
  {
    py::gil_scoped_release release;
    if (m.links && !material.interactionRangeGiven())
      m.interaction_range = interactionRangeFor(s, meanLinks);
    sim_ = std::make_unique<Simulation>(s, m, c.simulation);
    sim_->servo = c.servo;
    if (plates) {
      // as `demcrete run` sets a specimen up (protocol/lab_test.cpp)
      std::vector<Body> bodies = specimenBodies(s, 0.0, m.platen_friction, 1);
      if (confinement.membrane) {
        SpecimenMembrane mem = specimenMembrane(s, bodies, confinement, pressure, 1);
        sim_->setBodies(std::move(bodies), 1);
        sim_->attachMembrane(std::move(mem.membrane), mem.body, confinement.friction);
      } else {
        sim_->setBodies(std::move(bodies), 1);
      }
    }
  }
  gamma_ = m.interaction_range;
  box_ = s.box;
  // owned by a capsule, not by an array: no array in the chain of bases can be made
  // writeable, so neither can a view of it
  auto radii = std::make_unique<std::vector<double>>(s.radius);
  const double* data = radii->data();
  const py::capsule owner(radii.get(),
                          [](void* v) { delete static_cast<std::vector<double>*>(v); });
  radii.release();  // the capsule's now
  radii_ = readOnly(py::array_t<double>(py::ssize_t(s.size()), data, owner));
  if (plates) {
    ref_ = referenceOf(*sim_, interiorMargin_);
  } else {
    ref_.emplace();  // the displacements of snapshots only
    ref_->position0 = sim_->particles.position;
  }
}

Simulation& PySimulation::sim() { return const_cast<Simulation&>(std::as_const(*this).sim()); }

const Simulation& PySimulation::sim() const {
  if (stepper_ != std::thread::id() && stepper_ != std::this_thread::get_id())
    throw std::runtime_error("the simulation is stepping in another thread");
  return *sim_;
}

void PySimulation::step(std::int64_t n) {
  if (n < 0) throw ConfigError(fmt::format("step n = {}: allowed: an integer >= 0", n));
  Simulation& s = sim();
  const Busy busy(stepper_);
  stepChunks(s, n);
}

void PySimulation::stepChunks(Simulation& s, std::int64_t n) {
  std::int64_t done = 0;
  while (done < n) {
    {
      py::gil_scoped_release release;
      const auto start = Clock::now();
      do {
        s.step();
        ++done;
        // the runner's blow-up guard at the runner's steps (it only reads: the same bits)
        if (s.steps() % motionCheckInterval == 0)
          if (const auto problem = checkMotion(s)) throw BlowUpError(*problem);
      } while (done < n && Clock::now() - start < chunk_);
    }
    checkSignals();
  }
}

std::int64_t PySimulation::run(py::object self, std::int64_t steps,
                               std::optional<std::int64_t> every, py::object callback) {
  const std::int64_t interval = every.value_or(recordInterval_);
  if (steps < 0) throw ConfigError(fmt::format("run steps = {}: allowed: an integer >= 0", steps));
  if (interval <= 0)
    throw ConfigError(fmt::format("run every = {}: allowed: an integer > 0", interval));
  Simulation& s = sim();
  const Busy busy(stepper_);
  std::int64_t done = 0;
  while (done < steps) {
    const std::int64_t chunk = std::min(interval, steps - done);
    stepChunks(s, chunk);
    done += chunk;
    if (!callback.is_none() && chunk == interval) {
      // any true value stops it (a numpy bool too), None goes on
      const py::object stop = callback(self);
      if (stop.is_none()) continue;
      const int truth = PyObject_IsTrue(stop.ptr());
      if (truth < 0) throw py::error_already_set();
      if (truth) break;
    }
  }
  return done;
}

void PySimulation::requirePlates(const char* what) const {
  if (sim().bodies.empty())
    throw std::runtime_error(
        fmt::format("{}: this Simulation has no bodies (made with plates=False)", what));
}

const MacroReference& PySimulation::reference() { return *ref_; }

void PySimulation::controlsChanged() {
  if (sim_->steps() == 0 && !sim_->bodies.empty()) ref_ = referenceOf(*sim_, interiorMargin_);
}

int PySimulation::axisLength0Index(int axis) const {
  for (int d = 0; d < 3; ++d)
    if (ref_->axes[d] == axis) return d;
  return 0;
}

void PySimulation::setAxis(const std::string& axis, const py::kwargs& keys) {
  Simulation& s = sim();
  requirePlates("set_axis");
  const std::string where = fmt::format("set_axis(\"{}\")", axis);
  std::vector<int> axes;
  if (axis == "x" || axis == "y" || axis == "z")
    axes = {axis[0] - 'x'};
  else if (axis == "axial")
    axes = {s.loadingAxis()};
  else if (axis == "lateral")
    for (int a = 0; a < 3; ++a)
      if (a != s.loadingAxis()) axes.push_back(a);
  if (axes.empty())
    throw ConfigError(fmt::format(
        "set_axis axis = \"{}\": allowed: x, y, z, axial (y), lateral (x and z)", axis));
  const Goal g = readGoal(keys, where, true);
  for (int a : axes) {
    // a goal of a loading path, through the runner's own helper: the same doubles
    AxisGoal goal;
    switch (g.kind) {
      case Goal::Kind::fixed: goal.drive = AxisGoal::Drive::fixed; break;
      case Goal::Kind::removed: goal.drive = AxisGoal::Drive::removed; break;
      case Goal::Kind::strainRate:
        goal.drive = AxisGoal::Drive::strainRate;
        goal.strainRate = g.value;
        break;
      case Goal::Kind::stress:
        goal.drive = AxisGoal::Drive::stress;
        goal.stress = g.value;
        break;
      case Goal::Kind::velocity:
        for (std::size_t n = 0; n < s.bodies.size(); ++n)
          if (drivenAlong(s.bodies[n], a, s.loadingAxis())) {
            s.bodies[n].active = true;
            s.bodyControls[n] = bodyControl(g);
          }
        continue;
    }
    controlAxis(s.bodies, s.bodyControls, goal, g.value, a, s.loadingAxis(),
                ref_->length0[axisLength0Index(a)], 1.0, g.rate);
  }
  controlsChanged();
}

void PySimulation::setBody(py::handle body, const py::kwargs& keys) {
  Simulation& s = sim();
  requirePlates("set_body");
  const std::size_t count = s.bodies.size();
  std::size_t n = count;
  if (py::isinstance<py::str>(body)) {
    const std::string name = body.cast<std::string>();
    for (std::size_t k = 0; k < count; ++k)
      if (name == s.bodies[k].name) n = k;
  } else if (py::isinstance<py::int_>(body) && !py::isinstance<py::bool_>(body)) {
    // any size of integer, refused as out of range rather than as a failed cast
    int overflow = 0;
    const long long k = PyLong_AsLongLongAndOverflow(body.ptr(), &overflow);
    if (overflow == 0 && k >= 0 && std::size_t(k) < count) n = std::size_t(k);
  }
  if (n == count) {
    std::string names;
    for (const Body& b : s.bodies) names += (names.empty() ? "" : ", ") + b.name;
    throw ConfigError(fmt::format("set_body body = {}: allowed: {} or 0 .. {}",
                                  py::repr(body).cast<std::string>(), names, count - 1));
  }
  const Goal g = readGoal(keys, fmt::format("set_body(\"{}\")", s.bodies[n].name), false);
  s.bodies[n].active = g.kind != Goal::Kind::removed;
  s.bodyControls[n] = bodyControl(g);
  controlsChanged();
}

py::dict PySimulation::measure() {
  const Simulation& s = sim();
  requirePlates("measure");
  const MacroState m = demcrete::measure(s, reference());
  py::dict d;
  for (const CurveValue& v : curveValues(m, 1.0, s.bodies))
    if (v.name != "rate_factor") d[py::str(v.name)] = valueOf(v);
  return d;
}

py::list PySimulation::bodies() {
  const Simulation& s = sim();
  auto list3 = [](const Vec3& v) { return py::make_tuple(v.x, v.y, v.z); };
  const char* shapes[bodyShapeCount] = {"plane", "cylinder", "sphere", "mesh", "membrane"};
  py::list list;
  for (std::size_t n = 0; n < s.bodies.size(); ++n) {
    const Body& b = s.bodies[n];
    py::dict d;
    d["name"] = b.name;
    d["shape"] = shapes[int(b.shape)];
    d["position"] = list3(b.position);
    d["normal"] = list3(b.normal);
    d["radius"] = b.radius;
    d["velocity"] = list3(b.velocity);
    d["angular_velocity"] = list3(b.angularVelocity);
    d["radial_velocity"] = b.radialVelocity;
    d["force"] = list3(b.force);
    d["torque"] = list3(b.torque);
    d["normal_force"] = b.normalForce;
    if (b.goal != BodyGoal::none) {
      d["stress"] = bodyStress(s.bodies, int(n));
      d["area"] = bodyArea(s.bodies, int(n));
    }
    d["stiffness"] = b.stiffness;
    d["active"] = b.active;
    d["mode"] = modeName(s.bodyControls[n].mode);
    d["target"] = s.bodyControls[n].target;
    list.append(d);
  }
  return list;
}

void PySimulation::snapshot(py::handle out, py::object sliceAxis, py::object slicePosition,
                            py::object sliceThickness) {
  const Simulation& s = sim();
  const MacroReference& ref = reference();
  // the slice as a run's [output] table gives it, read by the same keys
  py::dict keys;
  keys["slice_axis"] = sliceAxis;
  keys["slice_position"] = slicePosition;
  keys["slice_thickness"] = sliceThickness;
  const toml::table table = tableOf(keys, "snapshot");
  TableReader r(table, "snapshot");
  SliceSettings slice;
  const std::string axis = r.choice("slice_axis", "none", {"none", "x", "y", "z"});
  slice.axis = axis == "none" ? -1 : axis[0] - 'x';
  if (slice.axis >= 0) {
    // the defaults of a run: the sample box's centre, 2 R_max
    const Vec3& lo3 = box_.lo;
    const Vec3& hi3 = box_.hi;
    const double lo = slice.axis == 0 ? lo3.x : (slice.axis == 1 ? lo3.y : lo3.z);
    const double hi = slice.axis == 0 ? hi3.x : (slice.axis == 1 ? hi3.y : hi3.z);
    const double rMax = *std::max_element(s.particles.radius.begin(), s.particles.radius.end());
    slice.position = r.quantity("slice_position", Dimension::length, 0.5 * (lo + hi), anyFinite());
    slice.thickness = r.quantity("slice_thickness", Dimension::length, 2 * rMax, positive());
  }
  r.allow({"slice_position", "slice_thickness"});
  r.finish();
  const std::string dir = std::filesystem::absolute(pathOf(out)).lexically_normal().string();
  auto [it, made] = snapshots_.try_emplace(dir, SnapshotSeries{slice, Snapshots(dir, slice)});
  SnapshotSeries& series = it->second;
  const SliceSettings& was = series.slice;
  if (!made && (was.axis != slice.axis || was.position != slice.position ||
                was.thickness != slice.thickness))
    throw ConfigError(fmt::format(
        "snapshot {}: another slice than this Simulation's earlier snapshots there; allowed: "
        "the same slice, or another folder",
        dir));
  // a second snapshot of a step replaces the first (the same files, rewritten), so that the
  // collections list each step once
  if (series.lastStep == s.steps()) {
    Snapshots::Entries spheres = series.snapshots.sphereEntries();
    Snapshots::Entries interactions = series.snapshots.interactionEntries();
    spheres.pop_back();
    interactions.pop_back();
    series.snapshots.restore(std::move(spheres), std::move(interactions));
  }
  series.snapshots.take(s, ref);
  series.lastStep = s.steps();
}

}  // namespace demcrete::python
