#include "protocol/lab_test.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "detect/link_detection.hpp"
#include "launch/python_scripts.hpp"
#include "protocol/run_outputs.hpp"
#include "protocol/snapshots.hpp"
#include "record/atomic_file.hpp"
#include "setup/config_reader.hpp"
#include "setup/packing.hpp"
#include "setup/sample_file.hpp"
#include "sim/state_hash.hpp"

namespace demcrete {

namespace {

using Clock = std::chrono::steady_clock;

double meanRadius(const Sample& s) {
  double sum = 0;
  for (double r : s.radius) sum += r;
  return s.radius.empty() ? 0 : sum / double(s.radius.size());
}

double boxSide(const Box& box, int axis, bool high) {
  const Vec3& v = high ? box.hi : box.lo;
  return axis == 0 ? v.x : (axis == 1 ? v.y : v.z);
}

// the slice of the snapshots: the config's, its position and thickness from the sample
// where the config leaves them out
SliceSettings sliceOf(const RunConfig& c, const Sample& sample, double rMax) {
  SliceSettings slice;
  slice.axis = c.sliceAxis;
  if (slice.axis >= 0) {
    const double lo = boxSide(sample.box, slice.axis, false),
                 hi = boxSide(sample.box, slice.axis, true);
    slice.position = c.slicePosition.value_or(0.5 * (lo + hi));
    slice.thickness = c.sliceThickness.value_or(2 * rMax);
  }
  return slice;
}

}  // namespace

LabTest runLabTest(const RunConfig& c, const LabTestOptions& options) {
  if (options.threads < 0)
    throw ConfigError(fmt::format("run --threads = {}: allowed: an integer > 0", options.threads));
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const std::filesystem::path& dir = options.out;
  const auto start = Clock::now();

  // the sample, and gamma for the requested mean link count unless the material gives it
  const Sample sample = c.pack ? generatePacking(c.pack->settings) : readSample(c.sampleFile);
  Material material = c.material;
  if (!c.interactionRangeGiven)
    material.interaction_range = interactionRangeFor(sample, c.meanLinks);

  Simulation sim(sample, material, c.simulation);
  sim.servo = c.servo;
  sim.addBoxPlates(sample.box, 0.0, material.platen_friction, 1);
  LabTest test;
  test.protocol = buildProtocol(c.protocol);
  const double rMax = *std::max_element(sample.radius.begin(), sample.radius.end());
  RunSettings settings;
  settings.recordInterval = c.recordInterval;
  settings.interiorMargin = c.interiorMargin * rMax;
  settings.heldLayer = c.protocol.held_layer > 0 ? c.protocol.held_layer : 2 * meanRadius(sample);
  const double dt0 = sim.timeStep();

  // snapshots go straight to DIR as the test runs (each file atomically)
  const SliceSettings slice = sliceOf(c, sample, rMax);
  std::optional<Snapshots> snapshots;
  if (c.snapshots) {
    snapshots.emplace(dir, slice);
    settings.snapshots = &*snapshots;
    settings.snapshotInterval = c.snapshotInterval;
  }

  test.log = runProtocol(sim, test.protocol, settings, options.progress);
  test.results = analyse(test.protocol, test.log);
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();

  nlohmann::ordered_json& summary = test.summary;
  summary = resultsJson(test.protocol, test.log, test.results);
  summary["n_particles"] = sample.size();
  summary["n_links"] = sim.initialLinks();
  summary["interaction_range"] = material.interaction_range;
  summary["mean_links"] = 2.0 * double(sim.initialLinks()) / double(sample.size());
  summary["dt"] = dt0;
  summary["dt_final"] = sim.timeStep();
  summary["critical_dt"] = sim.criticalTimeStep();
  summary["time_step_reductions"] = sim.timeStepReductions();
  summary["density_scaling"] = c.simulation.densityScaling;
  summary["steps"] = sim.steps();
  summary["time"] = sim.time();
  summary["wall_s"] = wall;
  summary["threads"] = omp_get_max_threads();
  summary["broken_links"] = sim.brokenLinks();
  summary["snapshots"] = snapshots ? snapshots->taken() : 0;
  summary["state_hash"] = fmt::format("{:016x}", stateHash(sim.particles));

  // everything is in memory: every file goes to a temporary first, and the set is renamed
  // only once all are written (the sample file is the same bits for the same config)
  std::filesystem::create_directories(dir);
  std::string sampleFile = c.sampleFile.string();
  if (c.pack) {
    sampleFile = (dir / "sample.sample").string();
    writeSample(sampleFile, sample);
  }
  std::ostringstream resolved;
  resolved << "# demcrete run: the config as resolved (every default filled in)\n"
           << resolvedRunTable(c, material.interaction_range,
                               std::filesystem::absolute(sampleFile).string(), slice.position,
                               slice.thickness)
           << "\n";
  AtomicFile resolvedFile(dir / "config.resolved.toml"), curveFile(dir / "curve.csv"),
      summaryFile(dir / "summary.json");
  resolvedFile.stream() << resolved.str();
  curveFile.stream() << curveCsv(test.protocol, test.log);
  summaryFile.stream() << summary.dump(2) << "\n";
  for (AtomicFile* f : {&curveFile, &summaryFile, &resolvedFile}) f->close();
  for (AtomicFile* f : {&curveFile, &summaryFile, &resolvedFile}) f->commit();
  // the results stand without their plots: a plotting failure is a warning
  if (options.plot) try {
      plotRun(dir.string());
    } catch (const std::exception& e) {
      test.warnings.push_back(e.what());
    }
  return test;
}

std::string maxStepsMessage(const LabTest& test) {
  const std::size_t k = test.log.stages.empty() ? 0 : test.log.stages.size() - 1;
  const std::string name = test.log.stages.empty() ? "" : test.log.stages.back().name;
  return fmt::format(
      "stage {}/{} \"{}\" reached protocol.max_steps = {} before its stop test; the results so "
      "far are written",
      k + 1, test.protocol.stages.size(), name, test.protocol.config.max_steps);
}

}  // namespace demcrete
