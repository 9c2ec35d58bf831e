#pragma once
// A lab test in memory, set up as runLabTest sets one up (protocol/lab_test.cpp) but with
// no files: a simulation in its six plates and a runner, which can be stepped to any step,
// checkpointed to bytes and restored from them in a fresh object, as a new process would.
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "boundary/specimen_bodies.hpp"
#include "core/hash.hpp"
#include "lab_test_fixture.hpp"
#include "protocol/quasistatic.hpp"
#include "protocol/run_checkpoint.hpp"
#include "protocol/run_outputs.hpp"
#include "setup/protocol_config.hpp"
#include "setup/run_config.hpp"
#include "sim/state_hash.hpp"

namespace demcrete::test {

inline Material withRange(Material m, const Sample& sample) {
  m.interaction_range = interactionRangeFor(sample, 12);
  return m;
}

class LabInMemory {
 public:
  // `confinement`: the rigid wall, or a membrane at the test's pressure `pressure`
  LabInMemory(const ProtocolConfig& config, const Material& m, const Sample& sample,
              std::int64_t recordInterval = 20, const ConfinementConfig& confinement = {},
              double pressure = 0)
      : protocol_(buildProtocol(config)), sim_(sample, withRange(m, sample), labTestSimulation()) {
    std::vector<Body> bodies = specimenBodies(sample, 0.0, m.platen_friction, 1);
    if (confinement.membrane) {
      SpecimenMembrane mem = specimenMembrane(sample, bodies, confinement, pressure, 1);
      sim_.setBodies(std::move(bodies), 1);
      sim_.attachMembrane(std::move(mem.membrane), mem.body, confinement.friction);
    } else {
      sim_.setBodies(std::move(bodies), 1);
    }
    const double rMax = *std::max_element(sample.radius.begin(), sample.radius.end());
    settings_.recordInterval = recordInterval;
    settings_.interiorMargin = 2 * rMax;
    settings_.heldLayer = 2 * rMax;
    settings_.speedRamp = speedRampOf(config.speed_ramp_transits, m, sample.box, 1);
    runner_ = std::make_unique<ProtocolRunner>(sim_, protocol_, settings_);
  }

  Simulation& sim() { return sim_; }
  ProtocolRunner& runner() { return *runner_; }
  const Protocol& protocol() const { return protocol_; }

  void start() { runner_->start(); }
  // steps until `step` (or the end)
  void runTo(std::int64_t step) {
    while (!runner_->done() && sim_.steps() < step) runner_->advance();
  }
  void runToEnd() {
    while (!runner_->done()) runner_->advance();
  }

  std::string checkpoint() const { return checkpointBytes(identity_, sim_, *runner_, outputs_); }
  void resume(const std::string& bytes) {
    CheckpointReader reader(bytes);
    reader.restore(sim_, *runner_, outputs_);
  }
  // the same streamed to a file and read back from it, as demcrete run does
  std::uint64_t checkpointTo(const std::filesystem::path& file) const {
    return writeCheckpoint(file, identity_, sim_, *runner_, outputs_);
  }
  void resumeFrom(const std::filesystem::path& file) {
    CheckpointReader reader = CheckpointReader::fromFile(file);
    reader.restore(sim_, *runner_, outputs_);
  }

  // what its checkpoints say of the outputs (curve.csv: no bytes)
  CheckpointOutputs& outputs() { return outputs_; }
  std::uint64_t hash() const { return stateHash(sim_); }
  std::string curve() const { return curveCsv(protocol_, runner_->log(), sim_.bodies); }

 private:
  Protocol protocol_;
  Simulation sim_;
  RunSettings settings_;
  std::unique_ptr<ProtocolRunner> runner_;
  RunIdentity identity_{1, 2, 3};
  CheckpointOutputs outputs_{0, fnvOffset, {}, {}, 0, 0};
};

// where each section of a checkpoint lies: [begin, end), its name, where its payload starts
struct Span {
  std::size_t begin, end;
  std::string name;
  std::size_t payload() const { return begin + 1 + name.size() + 8; }
};
inline std::vector<Span> sectionsOf(const std::string& file) {
  std::vector<Span> spans;
  std::size_t at = 20;
  while (at < file.size()) {
    const std::size_t nameLength = std::uint8_t(file[at]);
    std::uint64_t length = 0;
    std::memcpy(&length, file.data() + at + 1 + nameLength, 8);
    const std::size_t end = at + 1 + nameLength + 8 + std::size_t(length) + 4;
    spans.push_back({at, end, file.substr(at + 1, nameLength)});
    at = end;
  }
  return spans;
}

// the file with every section's checksum made to fit its bytes (a value changed behind them)
inline std::string withChecksums(std::string file) {
  for (const Span& s : sectionsOf(file)) {
    const std::uint32_t crc = crc32(std::string_view(file).substr(s.begin, s.end - 4 - s.begin));
    std::memcpy(file.data() + s.end - 4, &crc, 4);
  }
  return file;
}

inline ProtocolConfig protocolFromToml(const std::string& text) {
  const toml::table t = toml::parse(text);
  return readProtocolTable(t["protocol"].as_table());
}

// the four tests of the split-run checks, on the 300-sphere pack, each about a second
inline ProtocolConfig hydrostaticTest() {
  return protocolFromToml(
      "[protocol]\ntype = \"hydrostatic\"\np_max = \"50 MPa\"\npressure_rate = \"200 GPa/s\"\n");
}
inline ProtocolConfig triaxialTest() {
  return protocolFromToml(
      "[protocol]\ntype = \"triaxial\"\nconfinement = \"10 MPa\"\naxial_strain_limit = "
      "0.002\nstrain_rate = \"8 1/s\"\nunbalanced_max = 0.01\n");
}
inline ProtocolConfig tensionTest() {
  return protocolFromToml("[protocol]\ntype = \"uniaxial-tension\"\nstrain_rate = \"2 1/s\"\n");
}
// uniaxial compression whose platens come up to speed over 40 wave transits
inline ProtocolConfig rampedCompressionTest() {
  return protocolFromToml(
      "[protocol]\ntype = \"uniaxial-compression\"\nstrain_rate = \"4 1/s\"\n"
      "axial_strain_limit = 0.0015\nspeed_ramp_transits = 40\n");
}
// a proportional path from zero: the servo feeds the ratio's target forward from the axial
// stress of the two last readings, which a checkpoint must keep
inline ProtocolConfig proportionalTest() {
  return protocolFromToml(
      "[protocol]\ntype = \"path\"\n[[protocol.stage]]\nname = \"proportional\"\n"
      "axial = { strain_rate = \"8 1/s\" }\nlateral = { ratio = 0.5 }\n"
      "until = { axial_strain = 0.002 }\n");
}
inline ProtocolConfig compactionTest() {
  return protocolFromToml(
      "[protocol]\ntype = \"hydrostatic\"\np_max = \"150 MPa\"\npressure_rate = \"400 "
      "GPa/s\"\nunload = true\n");
}

}  // namespace demcrete::test
