// demcrete run CONFIG.toml [--out DIR] [--threads N]: one lab test (SPEC section 7) from a
// saved or generated sample; writes DIR/curve.csv, DIR/summary.json and
// DIR/config.resolved.toml (and DIR/sample.sample when it generated the sample), each
// atomically and only once the test has finished.
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "protocol/analysis.hpp"
#include "protocol/run_outputs.hpp"
#include "record/atomic_file.hpp"
#include "setup/config_reader.hpp"
#include "setup/link_detection.hpp"
#include "setup/packing.hpp"
#include "setup/run_config.hpp"
#include "setup/sample_file.hpp"
#include "sim/state_hash.hpp"

namespace demcrete {

namespace {

using Clock = std::chrono::steady_clock;

// a one-line status on a terminal, plain log lines every 10 s otherwise
class ProgressPrinter {
 public:
  ProgressPrinter() : terminal_(isatty(fileno(stderr)) != 0), last_(Clock::now()) {}

  void operator()(const Progress& p) {
    const auto now = Clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    const bool edge = p.stageDone || p.state->step == firstStep(p);
    if (!edge && since < (terminal_ ? 0.2 : 10.0)) return;
    last_ = now;
    const MacroState& m = *p.state;
    constexpr int width = 20;
    const int done = static_cast<int>(p.fraction * width);
    const std::string line = fmt::format(
        "stage {}/{} {:<21} [{}{}] {:3.0f} %  step {:>8}  eps1 {:+.4f} %  s1 {:8.2f} MPa  p "
        "{:7.2f} MPa  q {:8.2f} MPa  broken {}",
        p.stage + 1, p.stages, *p.stageName, std::string(done, '#'), std::string(width - done, '.'),
        100 * p.fraction, m.step, 100 * m.strain[0], m.stress[0] / 1e6, m.p / 1e6, m.q / 1e6,
        m.broken);
    if (terminal_)
      std::fprintf(stderr, "\r%s%s", line.c_str(), p.stageDone ? "\n" : "");
    else
      std::fprintf(stderr, "%s%s\n", line.c_str(), p.stageDone ? "  (stage done)" : "");
  }

 private:
  std::int64_t firstStep(const Progress& p) {
    if (p.stage != stage_) {
      stage_ = p.stage;
      first_ = p.state->step;
    }
    return first_;
  }
  bool terminal_;
  Clock::time_point last_;
  std::size_t stage_ = std::size_t(-1);
  std::int64_t first_ = 0;
};

double meanRadius(const Sample& s) {
  double sum = 0;
  for (double r : s.radius) sum += r;
  return s.radius.empty() ? 0 : sum / double(s.radius.size());
}

}  // namespace

int runRun(const std::string& config, const std::string& out, int threads, bool plot) {
  if (threads < 0)
    throw ConfigError(fmt::format("run --threads = {}: allowed: an integer > 0", threads));
  if (threads > 0) omp_set_num_threads(threads);
  const RunConfig c = readRunConfig(config);
  const std::filesystem::path dir = std::filesystem::path(out.empty() ? "out/run" : out);
  const auto start = Clock::now();

  // the sample, and gamma for the requested mean link count unless the material gives it
  const Sample sample = c.pack ? generatePacking(c.pack->settings) : readSample(c.sampleFile);
  Material material = c.material;
  if (!c.interactionRangeGiven)
    material.interaction_range = interactionRangeFor(sample, c.meanLinks);

  Simulation sim(sample, material, c.simulation);
  sim.servo = c.servo;
  sim.addBoxPlates(sample.box, 0.0, material.platen_friction, 1);
  const Protocol protocol = buildProtocol(c.protocol);
  const double rMax = *std::max_element(sample.radius.begin(), sample.radius.end());
  RunSettings settings;
  settings.recordInterval = c.recordInterval;
  settings.interiorMargin = c.interiorMargin * rMax;
  settings.heldLayer = c.protocol.held_layer > 0 ? c.protocol.held_layer : 2 * meanRadius(sample);
  const double dt0 = sim.timeStep();

  // snapshots go straight to DIR as the test runs (each file atomically)
  SliceSettings slice;
  slice.axis = c.sliceAxis;
  if (slice.axis >= 0) {
    const double lo =
        slice.axis == 0 ? sample.box.lo.x : (slice.axis == 1 ? sample.box.lo.y : sample.box.lo.z);
    const double hi =
        slice.axis == 0 ? sample.box.hi.x : (slice.axis == 1 ? sample.box.hi.y : sample.box.hi.z);
    slice.position = c.slicePosition.value_or(0.5 * (lo + hi));
    slice.thickness = c.sliceThickness.value_or(2 * rMax);
  }
  std::optional<Snapshots> snapshots;
  if (c.snapshots) {
    snapshots.emplace(dir, slice);
    settings.snapshots = &*snapshots;
    settings.snapshotInterval = c.snapshotInterval;
  }

  ProgressPrinter printer;
  const RunLog log = runProtocol(sim, protocol, settings, std::ref(printer));
  const TestResults results = analyse(protocol, log);
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();

  nlohmann::ordered_json summary = resultsJson(protocol, log, results);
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
  curveFile.stream() << curveCsv(protocol, log);
  summaryFile.stream() << summary.dump(2) << "\n";
  for (AtomicFile* f : {&curveFile, &summaryFile, &resolvedFile}) f->close();
  for (AtomicFile* f : {&curveFile, &summaryFile, &resolvedFile}) f->commit();
  fmt::print("{}\n", summary.dump(2));
  // the results stand without their plots: a plotting failure is a warning
  if (plot) try {
      plotRun(dir.string());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "demcrete: warning: %s\n", e.what());
    }
  return 0;
}

}  // namespace demcrete
