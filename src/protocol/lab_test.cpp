#include "protocol/lab_test.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "core/hash.hpp"
#include "core/ranks.hpp"
#include "detect/link_detection.hpp"
#include "launch/python_scripts.hpp"
#include "launch/slurm_tasks.hpp"
#include "protocol/crack_record.hpp"
#include "protocol/quasistatic.hpp"
#include "protocol/run_outputs.hpp"
#include "protocol/snapshots.hpp"
#include "protocol/splitting.hpp"
#include "protocol/stop_request.hpp"
#include "record/atomic_file.hpp"
#include "record/broken_link_csv.hpp"
#include "record/durable_file.hpp"
#include "record/folder_lock.hpp"
#include "setup/body_config.hpp"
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

double largestRadius(const Sample& s) {
  return *std::max_element(s.radius.begin(), s.radius.end());
}

// gamma for the requested mean link count unless the material gives it; a granular
// material has no links, so mean_links is not solved for (its gamma is never read)
double interactionRangeOf(const RunConfig& c, const Sample& sample) {
  if (!c.material.links) return c.material.interaction_range;
  return c.interactionRangeGiven ? c.material.interaction_range
                                 : interactionRangeFor(sample, c.meanLinks);
}

// the resolved config but where the sample lies and how often checkpoints are written
std::uint64_t configHash(const RunConfig& c, double gamma, const SliceSettings& slice) {
  toml::table t = resolvedRunTable(c, gamma, "", slice.position, slice.thickness);
  if (toml::table* sample = t["sample"].as_table()) sample->erase("file");
  if (toml::table* output = t["output"].as_table()) output->erase("checkpoint_interval");
  // (the bits do not depend on the ranks' cuts: sim/migration.hpp)
  if (toml::table* simulation = t["simulation"].as_table())
    simulation->erase("rebalance_threshold");
  std::ostringstream text;
  text << t;
  return fnv1a(text.str());
}

// the pressure a test confines at: the hydrostatic test's largest, else the confinement
double testPressure(const ProtocolConfig& p) {
  return p.type == "hydrostatic" ? p.p_max : p.confinement;
}

std::string signalName(int signal) {
  return signal == SIGINT    ? "SIGINT"
         : signal == SIGTERM ? "SIGTERM"
                             : fmt::format("signal {}", signal);
}

}  // namespace

RunIdentity labTestIdentity(const RunConfig& c, const Sample& sample, std::uint64_t build) {
  const SliceSettings slice = sliceOf(c, sample, largestRadius(sample));
  return {configHash(c, interactionRangeOf(c, sample), slice), sampleHash(sample), build};
}

LabTest runLabTest(const RunConfig& c, const LabTestOptions& options) {
  // on several ranks (mpirun, srun: sim/domain.hpp) every rank runs the test on its part of
  // the sample; rank 0 alone writes the folder
  const Ranks& ranks = options.ranks ? *options.ranks : Ranks::world();
  const bool writes = ranks.root();
  if (const std::string why = slurmTaskMismatch(ranks.size()); !why.empty()) throw ConfigError(why);
  if (options.threads < 0)
    throw ConfigError(fmt::format("run --threads = {}: allowed: an integer > 0", options.threads));
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const std::filesystem::path& dir = options.out;
  const auto start = Clock::now();
  const StopRequest stopRequest(options.handleSignals);
  auto say = [&](const std::string& line) {
    if (options.log && writes) options.log(line);
  };
  LabTest test;
  // each warning told once, as it comes, and kept with the results
  auto warn = [&](const std::string& w) {
    test.warnings.push_back(w);
    say("warning: " + w);
  };
  // an output folder that cannot be written, or that another run writes, is refused before
  // anything is made; the lock holds until the run returns
  std::optional<FolderLock> lock;
  std::string refused;
  if (writes) try {
      checkWritableFolder(dir);
      lock.emplace(dir);
    } catch (const std::runtime_error& e) {
      refused = fmt::format("run --out: {}", e.what());
    }
  if (ranks.any(!refused.empty())) throw ConfigError(refused);

  // the sample, and gamma for the requested mean link count unless the material gives it
  const Sample sample = c.pack ? generatePacking(c.pack->settings) : readSample(c.sampleFile);
  // the splitting test loads a disc across its diameter, and nothing else
  if (c.protocol.type == "brazilian" && !loadedAcrossDiameter(sample.shape, 1))
    throw ConfigError(fmt::format(
        "protocol.type = \"brazilian\": the sample is a {}{}; allowed: a disc sample ([pack] "
        "shape = \"disc\", its axis along z) loaded across its diameter by the y platens",
        shapeName(sample.shape.kind),
        sample.shape.round() && sample.shape.axis == 1 ? " with its axis along the loading axis y"
                                                       : ""));
  // an impact: a free slab (no membrane) and the damping of the shot (none unless asked)
  const bool impact = c.protocol.type == "impact";
  if (impact && c.confinement.membrane)
    throw ConfigError(
        "specimen.confinement = \"membrane\": not with protocol.type = \"impact\"; allowed: "
        "\"rigid\" (the faces are free in an impact)");
  // the waves are what an impact computes: the spheres keep their masses
  if (impact && c.simulation.densityScaling)
    throw ConfigError(
        "simulation.density_scaling = true: not with protocol.type = \"impact\"; allowed: "
        "false");
  if (impact)
    for (const Body& b : c.bodies.bodies)
      if (b.name == "projectile")
        throw ConfigError(
            "body.name = \"projectile\": the name of the impact's projectile; allowed: another "
            "name");
  Material material = c.material;
  material.interaction_range = interactionRangeOf(c, sample);
  if (impact) material.damping = c.protocol.impact.damping;

  SimulationSettings settingsOfSim = c.simulation;
  settingsOfSim.ranks = &ranks;
  if (impact) {  // the projectile moves max_travel R_min a step at most
    settingsOfSim.maxTimeStep = c.protocol.impact.max_travel *
                                *std::min_element(sample.radius.begin(), sample.radius.end()) /
                                c.protocol.impact.velocity;
    // compaction under the nose stiffens the links within a few hundred steps
    settingsOfSim.timeStepCheckInterval = impactTimeStepCheckInterval;
  }
  Simulation sim(sample, material, settingsOfSim);
  sim.servo = c.servo;
  for (const TriangleMesh& mesh : c.bodies.meshes) sim.addMesh(mesh);
  std::vector<Body> bodies = runBodies(sample, c.bodies.bodies, 0.0, material.platen_friction, 1);
  if (impact) {
    Body projectile = impactProjectile(c.protocol.impact, sample);
    // an STL projectile's triangles, after the [[body]] meshes
    if (projectile.shape == BodyShape::mesh)
      projectile.mesh = sim.addMesh(projectileMesh(c.protocol.impact));
    bodies.push_back(std::move(projectile));
  }
  if (c.confinement.membrane) {
    SpecimenMembrane m =
        specimenMembrane(sample, bodies, c.confinement, testPressure(c.protocol), 1);
    sim.setBodies(std::move(bodies), 1);
    sim.attachMembrane(std::move(m.membrane), m.body, c.confinement.friction);
  } else {
    sim.setBodies(std::move(bodies), 1);
  }
  test.protocol = buildProtocol(c.protocol);
  const double rMax = largestRadius(sample);
  RunSettings settings;
  settings.recordInterval = c.recordInterval;
  settings.interiorMargin = c.interiorMargin * rMax;
  settings.heldLayer = c.protocol.held_layer > 0 ? c.protocol.held_layer : 2 * meanRadius(sample);
  settings.speedRamp =
      speedRampOf(c.protocol.speed_ramp_transits, material, sample.box, sim.loadingAxis());

  // snapshots go straight to DIR as the test runs (each file atomically)
  const SliceSettings slice = sliceOf(c, sample, rMax);
  std::optional<Snapshots> snapshots;
  if (c.snapshots) {
    snapshots.emplace(dir, slice, ranks);
    settings.snapshots = &*snapshots;
    settings.snapshotInterval = c.snapshotInterval;
  }
  const RunIdentity identity = {configHash(c, material.interaction_range, slice),
                                sampleHash(sample), buildHash()};

  // a fresh start, or the state of the checkpoint and the outputs cut back to it
  ProtocolRunner runner(sim, test.protocol, settings,
                        writes ? options.progress : std::function<void(const Progress&)>{});
  CheckpointOutputs saved;
  AppendFile curve;
  const std::filesystem::path curvePath = dir / "curve.csv";
  if (writes) removeStaleTemporaries(dir);
  std::error_code ignored;
  if (options.resume) {
    const auto begin = Clock::now();
    const Resumed resumed = resumeCheckpoint(dir, identity, sim, runner, saved);
    // every rank read the same file (a file system that shows the ranks different ones, or
    // a read failing on one rank alone, would mix two states)
    const double fromMain = resumed.file == checkpointFile(dir) ? 1 : 0;
    if (ranks.min(double(resumed.step)) != ranks.max(double(resumed.step)) ||
        ranks.min(fromMain) != ranks.max(fromMain))
      throw std::runtime_error(fmt::format(
          "--resume: the ranks read different checkpoints ({} at step {} on rank {}); the "
          "output folder must be one file system that every rank sees alike",
          resumed.file.string(), resumed.step, ranks.rank()));
    const double restoring = std::chrono::duration<double>(Clock::now() - begin).count();
    for (const std::string& w : resumed.warnings) warn(w);
    // a damaged checkpoint goes, so that the next one does not push the good previous out
    // (every rank read the same file: sim/migration.hpp)
    if (writes && resumed.file != checkpointFile(dir))
      std::filesystem::remove(checkpointFile(dir), ignored);
    if (writes) curve = AppendFile::resume(curvePath, saved.curveLength, saved.curveHash);
    if (snapshots) snapshots->restore(saved.spheres, saved.interactions);
    test.checkpoint = resumed.file;
    test.checkpointStep = resumed.step;
    say(fmt::format("resumed from {} at step {} (read and restored in {:.2f} s)",
                    resumed.file.string(), resumed.step, restoring));
  } else {
    // no result of an earlier run in this folder stays beside the new curve
    if (writes) {
      std::filesystem::remove(dir / "summary.json", ignored);
      std::filesystem::remove(dir / "broken_links.csv", ignored);
      removeCheckpoints(dir);
      curve = AppendFile::create(curvePath);
      curve.append(curveHeader(sim.bodies));
    }
    saved.initialTimeStep = sim.timeStep();
    runner.start();
  }
  // a disc loaded across its diameter, and an impact: the broken links as they break (the
  // crack pattern, the damage by depth)
  const bool splitting = loadedAcrossDiameter(sample.shape, sim.loadingAxis());
  const bool breaks = splitting || impact;
  CrackRecord cracks;
  if (breaks && options.resume) cracks.restore(std::move(saved.cracks), sim);
  if (breaks) cracks.observe(sim);
  std::size_t rowsWritten = options.resume ? runner.log().rows.size() : 0;
  auto writeRows = [&] {
    const RunLog& log = runner.log();
    for (; rowsWritten < log.rows.size(); ++rowsWritten)
      if (writes) curve.append(curveRow(test.protocol, log, rowsWritten, sim.bodies));
  };
  auto elapsed = [&] {
    return saved.wallSeconds + std::chrono::duration<double>(Clock::now() - start).count();
  };
  auto lastCheckpoint = [&] {
    return test.checkpoint.empty()
               ? std::string("no checkpoint was written")
               : fmt::format("the last checkpoint is {} (step {}): resume from it with --resume",
                             test.checkpoint.string(), test.checkpointStep);
  };
  auto checkpointNow = [&] {
    if (writes) curve.sync();
    CheckpointOutputs now{curve.length(),        curve.hash(),       {}, {}, elapsed(),
                          saved.initialTimeStep, cracks.whole(ranks)};
    if (snapshots) {
      now.spheres = snapshots->sphereEntries();
      now.interactions = snapshots->interactionEntries();
    }
    const auto begin = Clock::now();
    std::uint64_t bytes = 0;
    try {
      // the snapshots it lists are on disk before it is
      if (snapshots) snapshots->sync();
      bytes = writeCheckpoint(checkpointFile(dir), identity, sim, runner, now);
    } catch (const std::runtime_error& e) {
      // a failure between the two renames leaves the last one as DIR/checkpoint.previous
      const std::filesystem::path previous = previousOf(checkpointFile(dir));
      if (!test.checkpoint.empty() && !std::filesystem::exists(checkpointFile(dir), ignored) &&
          std::filesystem::exists(previous, ignored))
        test.checkpoint = previous;
      throw std::runtime_error(
          fmt::format("the checkpoint at step {} was not written ({})", sim.steps(), e.what()));
    }
    test.checkpoint = checkpointFile(dir);
    test.checkpointStep = sim.steps();
    say(fmt::format("checkpoint at step {}: {} ({:.1f} MB in {:.2f} s)", sim.steps(),
                    test.checkpoint.string(), double(bytes) / 1e6,
                    std::chrono::duration<double>(Clock::now() - begin).count()));
  };

  // the steps: rows appended as they are recorded, checkpoints when due
  try {
    writeRows();
    auto due = Clock::now() + std::chrono::duration<double>(c.checkpointInterval);
    while (!runner.done()) {
      runner.advance();
      if (breaks) cracks.observe(sim);
      writeRows();
      if (runner.done()) break;
      // (on several ranks, what any rank asks: a signal, rank 0's clock; one sum of the two)
      const bool stopHere =
          stopRequest.requested() || (options.stopAtStep > 0 && sim.steps() == options.stopAtStep);
      const bool dueHere = writes && c.checkpointInterval > 0 && Clock::now() >= due;
      const std::int64_t asked = ranks.sum(std::int64_t(stopHere) + (std::int64_t(dueHere) << 32));
      const bool stop = (asked & 0xFFFFFFFF) != 0;
      if (stop || (asked >> 32) != 0) {
        checkpointNow();
        due = Clock::now() + std::chrono::duration<double>(c.checkpointInterval);
      }
      if (stop) {
        test.interrupted = true;
        test.signal = stopRequest.signal();
        test.log = runner.log();
        test.bodies = sim.bodies;
        return test;
      }
    }
  } catch (const std::runtime_error& e) {
    // a failure of the run; anything else (a front end's callback raising) passes unchanged
    throw std::runtime_error(fmt::format("{}; {}", e.what(), lastCheckpoint()));
  }
  test.log = std::move(runner.log());
  test.bodies = sim.bodies;
  test.results = analyse(test.protocol, test.log);
  const double wall = elapsed();

  // a disc across its diameter: the platens' stress is nominal (force / D t), not a uniaxial
  // stress, so no sigma_c, E or nu is read off it; the splitting strength instead
  const auto split =
      readSplitting(test.log, test.results, sim.bodies, sample.shape, sim.loadingAxis());
  if (split) {
    test.results.sigma_c.reset();
    test.results.young.reset();
    test.results.youngPlatens.reset();
    test.results.poisson.reset();
    test.results.modulusBasis.clear();
  }
  // (on several ranks, rank 0's: the record and the craters of one rank)
  const std::vector<BrokenLink> crackLinks =
      breaks ? cracks.whole(ranks) : std::vector<BrokenLink>{};
  const Craters craters = impact ? cratersOf(sim, test.log.reference.position0, sample.box,
                                             shotAt(c.protocol.impact, sample.box))
                                 : Craters{};
  nlohmann::ordered_json& summary = test.summary;
  summary = resultsJson(test.protocol, test.log, test.results);
  if (split) {
    summary["splitting_load"] = split->peakLoad;
    summary["splitting_strength"] = split->strength;
    summary["splitting_eps1_at_peak"] = split->eps1AtPeak;
    summary["splitting_peak_found"] = split->peakFound;
  }
  if (splitting) {
    summary["crack_links"] = crackLinks.size();
    summary["crack_band_fraction"] =
        crackBandFraction(crackLinks, sample.box, sample.shape, sim.loadingAxis());
    summary["crack_band_width"] = crackBandWidthFraction * sample.shape.diameter;
  }
  if (impact)
    summary["impact"] = impactJson(c.protocol.impact, sample, test.log, runner.impact(),
                                   sim.bodies[std::size_t(runner.impact().projectile)],
                                   saved.initialTimeStep, crackLinks, craters);
  summary["n_particles"] = sample.size();
  summary["n_links"] = sim.initialLinks();
  summary["links"] = material.links;
  if (material.links)
    summary["interaction_range"] = material.interaction_range;
  else
    summary["interaction_range"] = nullptr;  // no links: no gamma
  summary["mean_links"] = 2.0 * double(sim.initialLinks()) / double(sample.size());
  summary["dt"] = saved.initialTimeStep;
  summary["dt_final"] = sim.timeStep();
  summary["critical_dt"] = sim.criticalTimeStep();
  summary["time_step_reductions"] = sim.timeStepReductions();
  summary["skin"] = c.simulation.skinFraction;  // the Verlet skin, in R_min
  summary["contact_rebuilds"] = sim.detection().rebuilds();
  summary["density_scaling"] = c.simulation.densityScaling;
  // which damping the energy balance's D_damping is
  summary["damping"] = {{"kind", material.damping > 0 ? "local (Cundall)" : "none"},
                        {"coefficient", material.damping}};
  // how quasi-static each stage was (docs/QUASISTATIC.md), and the run's largest
  const std::vector<std::optional<double>> inertial = stageInertialNumbers(
      test.log, 2 * meanRadius(sample), material.density * sim.densityScaling().meanFactor);
  double inertialMax = 0;
  for (std::size_t k = 0; k < inertial.size() && k < summary["stages"].size(); ++k)
    if (inertial[k]) {
      summary["stages"][k]["inertial_number"] = *inertial[k];
      inertialMax = std::max(inertialMax, *inertial[k]);
    }
  summary["inertial_number"] = inertialMax;
  summary["steps"] = sim.steps();
  summary["time"] = sim.time();
  summary["wall_s"] = wall;
  summary["threads"] = omp_get_max_threads();
  summary["ranks"] = ranks.size();
  // the cuts' moves of this process (a resume counts from its start) and the spheres that
  // changed owner with them (sim/migration.hpp)
  summary["rebalances"] = sim.domain().rebalances;
  summary["migrated_spheres"] = sim.domain().migratedSpheres;
  summary["broken_links"] = sim.brokenLinks();
  summary["snapshots"] = snapshots ? snapshots->taken() : 0;
  summary["state_hash"] = fmt::format("{:016x}", stateHash(sim));
  // how many ranks each body touches (their spheres' contacts with it, at the end)
  nlohmann::ordered_json bodyRanks = nlohmann::ordered_json::object();
  for (std::size_t n = 0; n < sim.bodies.size(); ++n) {
    bool touches = false;
    for (const Index b : sim.bodyContacts.b) touches = touches || b == n;
    bodyRanks[sim.bodies[n].name] = ranks.sum(std::int64_t(touches));
  }
  summary["body_ranks"] = bodyRanks;
  summary["build"] = buildJson();

  if (!writes) return test;
  // the curve is whole; the other files go to temporaries first, and the set is renamed
  // only once all are written (the sample file is the same bits for the same config)
  curve.sync();
  curve.close();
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
  AtomicFile resolvedFile(dir / "config.resolved.toml"), summaryFile(dir / "summary.json");
  resolvedFile.stream() << resolved.str();
  summaryFile.stream() << summary.dump(2) << "\n";
  std::vector<AtomicFile*> files = {&summaryFile, &resolvedFile};
  std::optional<AtomicFile> cracksFile;
  if (breaks) {
    cracksFile.emplace(dir / "broken_links.csv");
    cracksFile->stream() << brokenLinksCsv(crackLinks);
    files.push_back(&*cracksFile);
  }
  for (AtomicFile* f : files) f->close();
  for (AtomicFile* f : files) f->commit();
  // the test is done: its checkpoints have nothing more to give
  removeCheckpoints(dir);
  test.checkpoint.clear();
  // the results stand without their plots: a plotting failure is a warning
  if (options.plot) try {
      plotRun(dir.string());
    } catch (const std::exception& e) {
      warn(e.what());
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

std::string interruptedMessage(const LabTest& test) {
  const std::string by = test.signal ? signalName(test.signal) : std::string("a planned stop");
  return fmt::format(
      "stopped by {} at step {}, checkpoint {} written; continue with demcrete run CONFIG --out "
      "DIR --resume",
      by, test.checkpointStep, test.checkpoint.string());
}

}  // namespace demcrete
