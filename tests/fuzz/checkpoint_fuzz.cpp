// Fuzz target: the checkpoint reader (protocol/run_checkpoint.hpp) on a small lab test, with
// the sections' checksums checked (what resuming does) and without them (so that mutations
// reach what reads the payloads), then a few steps of what it restored. Only FormatError may
// come out of the reader, and nothing may be allocated beyond the input's size.
// DEMCRETE_FUZZ_WRITE_SEED=FILE writes a real checkpoint of the test to FILE and exits (the
// fuzzing's seed).
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "fuzz_input.hpp"
#include "protocol/analysis.hpp"
#include "protocol/run_checkpoint.hpp"
#include "setup/protocol_config.hpp"

namespace {

using namespace demcrete;

// 36 spheres on a slightly uneven lattice, in their plates, a hydrostatic test under way
struct Fixture {
  Sample sample;
  Protocol protocol;
  std::unique_ptr<Simulation> sim;
  std::string seed;

  Fixture() {
    const double r = 1e-3, spacing = 2.05e-3;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 3; ++k) {
          sample.position.push_back(
              {(i + 0.5) * spacing, (j + 0.5) * spacing, (k + 0.5) * spacing});
          sample.radius.push_back(r * (1 + 0.01 * ((i + 2 * j + 3 * k) % 5)));
        }
    sample.box = {{0, 0, 0}, {3 * spacing, 4 * spacing, 3 * spacing}};
    ProtocolConfig c;
    c.type = "hydrostatic";
    c.p_max = 5e6;
    c.pressure_rate = 1e12;
    protocol = buildProtocol(c);
    Material m;
    m.interaction_range = 1.2;
    sim = std::make_unique<Simulation>(sample, m, SimulationSettings{});
    sim->addBoxPlates(sample.box, 0.0, m.platen_friction, 1);
    RunSettings settings;
    settings.recordInterval = 5;
    ProtocolRunner runner(*sim, protocol, settings);
    runner.start();
    for (int s = 0; s < 40 && !runner.done(); ++s) runner.advance();
    seed = checkpointBytes({1, 2, 3}, *sim, runner,
                           CheckpointOutputs{1, 2, {{0.0, "a.vtp"}}, {}, 3, 4});
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

// a checkpoint restored must run: a few steps (a count or an index taken without a check
// against the simulation shows here, under ASan), the analysis of its log, a checkpoint again
void restore(std::string_view bytes, bool checksums) {
  const Fixture& f = fixture();
  Simulation sim = *f.sim;
  ProtocolRunner runner(sim, f.protocol, RunSettings{});
  CheckpointOutputs outputs;
  try {
    CheckpointReader reader(bytes, checksums);
    reader.restore(sim, runner, outputs);
  } catch (const FormatError&) {
    return;
  }
  try {
    for (int s = 0; s < 3 && !runner.done(); ++s) runner.advance();
    analyse(f.protocol, runner.log());
    checkpointBytes({1, 2, 3}, sim, runner, outputs);
  } catch (const std::runtime_error&) {  // a blow-up of made-up values, say
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const Fixture& f = fixture();
  if (const char* file = std::getenv("DEMCRETE_FUZZ_WRITE_SEED")) {
    std::FILE* out = std::fopen(file, "wb");
    if (!out || std::fwrite(f.seed.data(), 1, f.seed.size(), out) != f.seed.size()) std::exit(1);
    std::fclose(out);
    std::exit(0);
  }
  // its own checkpoint reads back
  Simulation sim = *f.sim;
  ProtocolRunner runner(sim, f.protocol, RunSettings{});
  CheckpointOutputs outputs;
  CheckpointReader(f.seed).restore(sim, runner, outputs);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes = demcrete::fuzz::text(data, size);
  restore(bytes, true);
  restore(bytes, false);
  return 0;
}
