#pragma once
// A small packed sample (800 spheres, 25 x 50 x 25 mm), a tiny one (300 spheres, for
// checks of the mechanism rather than of the material) and a runner of the lab tests on
// them, for the protocol checks.
#include <algorithm>

#include "boundary/specimen_bodies.hpp"
#include "detect/link_detection.hpp"
#include "protocol/analysis.hpp"
#include "protocol/runner.hpp"
#include "setup/packing.hpp"
#include "setup/protocol_config.hpp"
#include "sim/state_hash.hpp"

namespace demcrete::test {

inline const Sample& smallPack() {
  static const Sample sample = [] {
    PackSettings s;
    s.box = {0.025, 0.05, 0.025};
    s.n_particles = 800;
    s.compacity = 0.58;
    s.seed = 3;
    return generatePacking(s);
  }();
  return sample;
}

// a cylinder 20 mm across and 40 mm high, axis y, at the tiny sample's sphere sizes
inline const Sample& tinyCylinder() {
  static const Sample sample = [] {
    PackSettings s;
    s.shape = {ShapeKind::cylinder, 1, 0.02, 0.04};
    s.box = {0.02, 0.04, 0.02};
    s.n_particles = 236;  // 300 x pi / 4
    s.compacity = 0.55;
    s.seed = 2;
    return generatePacking(s);
  }();
  return sample;
}

inline const Sample& tinyPack() {
  static const Sample sample = [] {
    PackSettings s;
    s.box = {0.02, 0.04, 0.02};
    s.n_particles = 300;
    s.compacity = 0.55;
    s.seed = 2;
    return generatePacking(s);
  }();
  return sample;
}

// no strength, no compaction: the links stay linear elastic
inline Material elasticOnly(Material m = {}) {
  m.tensile_strength = 1e15;
  m.cohesion = 1e15;
  m.eps_max = 0.5;
  m.rolling_plasticity = 1e6;
  return m;
}

struct LabRun {
  RunLog log;
  TestResults results;
  std::uint64_t hash = 0;
  std::size_t initialLinks = 0;
};

inline LabRun runLab(const ProtocolConfig& config, Material m, std::int64_t recordInterval = 50,
                     const Sample& sample = smallPack()) {
  m.interaction_range = interactionRangeFor(sample, 12);
  Simulation sim(sample, m, SimulationSettings{});
  sim.setBodies(specimenBodies(sample, 0.0, m.platen_friction, 1), 1);
  const Protocol protocol = buildProtocol(config);
  RunSettings settings;
  settings.recordInterval = recordInterval;
  const double rMax = *std::max_element(sample.radius.begin(), sample.radius.end());
  settings.interiorMargin = 2 * rMax;
  settings.heldLayer = 2 * rMax;
  LabRun run;
  run.log = runProtocol(sim, protocol, settings);
  run.results = analyse(protocol, run.log);
  run.initialLinks = sim.initialLinks();
  run.hash = stateHash(sim);
  return run;
}

// a loading path from its stages' TOML (and any [protocol] settings before them)
inline ProtocolConfig pathOf(const std::string& stages, const std::string& settings = "") {
  const toml::table t = toml::parse("[protocol]\ntype = \"path\"\n" + settings + stages);
  return readProtocolTable(t["protocol"].as_table());
}

inline ProtocolConfig protocolOf(const std::string& type) {
  ProtocolConfig c;
  c.type = type;
  return c;
}

}  // namespace demcrete::test
