#pragma once
// A lab test's checkpoint (docs/RELIABILITY.md): DIR/checkpoint, the one before it kept as
// DIR/checkpoint.previous, both replaced durably (record/durable_file.hpp). A versioned
// binary file of sections, each with its CRC-32 (record/binary_sections.hpp), in this order:
//   identity          what it belongs to: the hashes of the config, the sample and the
//                     build, and its step and time
//   time loop, plates, particles, links, contacts, plate contacts, detection
//                     the simulation (Simulation::writeState)
//   run log, runner   the runner (ProtocolRunner::writeState)
//   outputs           curve.csv's length and hash, the snapshots' collections, the wall
//                     time so far and the first time step
// A damaged file (truncated, a bit flipped, not a checkpoint) is refused naming the section;
// when the previous one is whole, the run resumes from it with a warning. A checkpoint of
// another config, sample or build is refused.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "model/sample.hpp"
#include "protocol/runner.hpp"
#include "protocol/snapshots.hpp"
#include "record/binary_sections.hpp"
#include "record/broken_link_csv.hpp"
#include "sim/simulation.hpp"

namespace demcrete {

// 2: the plates became bodies (a "bodies" and a "body contacts" section, the rows' body
// readings); 3: a stage keeps the axial stress before its last reading (the servo's feed
// forward of a ratio); 4: each body keeps its servo's measured response (the feed forward of
// any moving target); 5: the energy balance's ledger (section "energy"); 6: free bodies (a
// body's angular momentum, detection's body poses at the body contacts' own build, the
// impact's stop-test memory: the stage's time, slowness and exit, the run's penetration and
// exit time); 7: a link's peak opening under a rate law (laws/tensile_rate.hpp)
inline constexpr std::uint32_t checkpointVersion = 7;
inline constexpr std::string_view checkpointMagic = "DMCRTCKP";

// what a checkpoint belongs to: 64-bit FNV-1a hashes
struct RunIdentity {
  std::uint64_t config = 0;  // the resolved config, but where the sample file lies and how
                             // often checkpoints are written
  std::uint64_t sample = 0;  // the sample's spheres and box (sampleHash)
  std::uint64_t build = 0;   // the program's bytes (buildHash)
  bool operator==(const RunIdentity&) const = default;
};

std::uint64_t sampleHash(const Sample& sample);
// the bytes of a program file
std::uint64_t programHash(const std::filesystem::path& program);
// programHash of the file that holds this code: the executable, or the shared module a
// front end loaded (computed once)
std::uint64_t buildHash();

// beside the simulation and the runner
struct CheckpointOutputs {
  std::uint64_t curveLength = 0, curveHash = 0;  // curve.csv so far (AppendFile)
  Snapshots::Entries spheres, interactions;      // the .pvd collections so far
  double wallSeconds = 0;                        // the run's wall time so far [s]
  double initialTimeStep = 0;                    // summary.json's dt [s]
  std::vector<BrokenLink> cracks;                // a splitting test's links broken so far
};

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::filesystem::path checkpointFile(const std::filesystem::path& dir);  // DIR/checkpoint

// the checkpoint's bytes in memory (the tests, the fuzzer)
std::string checkpointBytes(const RunIdentity& identity, const Simulation& sim,
                            const ProtocolRunner& runner, const CheckpointOutputs& outputs);
// the checkpoint streamed to FILE (replaced durably, record/durable_file.hpp), never whole in
// memory: its sections are written twice, once to measure them and once to the file
// (record/binary_sections.hpp); returns its size in bytes
std::uint64_t writeCheckpoint(const std::filesystem::path& file, const RunIdentity& identity,
                              const Simulation& sim, const ProtocolRunner& runner,
                              const CheckpointOutputs& outputs);

// a checkpoint, in memory or read from its file a window at a time: the header and every
// section's checksum are checked when it is made (FormatError naming the section), before
// identity() is read or restore() used; a file that cannot be read, std::runtime_error
class CheckpointReader {
 public:
  explicit CheckpointReader(std::string_view bytes, bool checksums = true);
  static CheckpointReader fromFile(const std::filesystem::path& file);
  const RunIdentity& identity() const { return identity_; }
  std::int64_t step() const { return step_; }
  // curve.csv's length and hash at the checkpoint (the start of section 11 "outputs")
  std::pair<std::uint64_t, std::uint64_t> curve() const;
  // onto a simulation and a runner built from the same config and sample
  void restore(Simulation& sim, ProtocolRunner& runner, CheckpointOutputs& outputs);

 private:
  explicit CheckpointReader(SectionReader sections);
  SectionReader sections_;
  RunIdentity identity_;
  std::int64_t step_ = 0;
  double time_ = 0;
};

// DIR/checkpoint restored, or DIR/checkpoint.previous when the first is missing or damaged
// (a warning says so); CheckpointError, one line, when neither can be used or the
// checkpoint belongs to another identity
struct Resumed {
  std::filesystem::path file;
  std::int64_t step = 0;
  std::vector<std::string> warnings;
};
Resumed resumeCheckpoint(const std::filesystem::path& dir, const RunIdentity& identity,
                         Simulation& sim, ProtocolRunner& runner, CheckpointOutputs& outputs);

// whether `demcrete run --resume` would resume from DIR's checkpoint (campaign, calibrate)
struct CheckpointInfo {
  bool found = false;   // DIR/checkpoint or DIR/checkpoint.previous is there
  bool usable = false;  // one of them whole, of this identity, and DIR/curve.csv starts with
                        // the bytes it saw
  std::int64_t step = 0;
  std::string problem;  // why not, in one line
};
CheckpointInfo inspectCheckpoint(const std::filesystem::path& dir, const RunIdentity& identity);

// DIR/checkpoint and DIR/checkpoint.previous, and what killed runs left half-written in DIR
// and DIR/snapshots (FILE.tmpPID; those of a process still alive are left)
void removeCheckpoints(const std::filesystem::path& dir);
void removeStaleTemporaries(const std::filesystem::path& dir);

}  // namespace demcrete
