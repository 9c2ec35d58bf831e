// Fuzz target: a run config as TOML bytes through the whole validation of `demcrete run`
// (setup/run_config.hpp: the sample source, [material] and its units, [protocol] with its
// presets and stages, [simulation], [output]). Only ConfigError may come out. A material
// file is always examples/paper/calibrated.toml, so that no input makes it read another file.
#include "fuzz_input.hpp"
#include "setup/config_reader.hpp"
#include "setup/run_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  toml::table root;
  try {
    root = toml::parse(demcrete::fuzz::text(data, size));
  } catch (const toml::parse_error&) {
    return 0;
  }
  if (toml::table* material = root["material"].as_table(); material && material->contains("file"))
    material->insert_or_assign("file", "calibrated.toml");
  try {
    const demcrete::RunConfig c =
        demcrete::readRunTable(root, DEMCRETE_SOURCE_DIR "/examples/paper");
    // what run writes of it reads back
    (void)demcrete::resolvedRunTable(c, 1.4, "sample.sample", 0, 1);
  } catch (const demcrete::ConfigError&) {
  }
  return 0;
}
