// demcrete pack [CONFIG.toml] --out SAMPLE [--export-text FILE.txt] [--import FILE.txt]
#include <chrono>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "record/sample_report.hpp"
#include "setup/config_reader.hpp"
#include "setup/pack_config.hpp"
#include "setup/packing.hpp"
#include "setup/sample_file.hpp"
#include "setup/sample_measures.hpp"

namespace demcrete {

int packCommand(const std::string& config, const std::string& out, const std::string& exportText,
                const std::string& importText) {
  const PackConfig c = readPackConfig(config);
  const auto start = std::chrono::steady_clock::now();

  // the sample: generated, or imported with the config's box if it gives one
  Sample sample;
  PackingLog log;
  if (importText.empty()) {
    sample = generatePacking(c.settings, &log);
  } else {
    if (!c.generationKeys.empty())
      throw ConfigError(fmt::format(
          "pack.{}: not used with --import (the spheres come from {}); allowed with --import: "
          "box, mean_links",
          c.generationKeys.front(), importText));
    std::optional<Box> box;
    if (c.boxGiven) box = Box{{0, 0, 0}, c.settings.box};
    sample = importSphereText(importText, box);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // measure before writing, so that a failed run leaves earlier outputs as they were
  SampleReport report = measureSample(sample, c.mean_links);
  report.source = importText.empty() ? "generated" : importText;
  report.generation_seconds = seconds;
  report.relaxation_iterations = log.iterations;
  writeSample(out, sample);
  if (!exportText.empty()) exportSphereText(exportText, sample);

  nlohmann::ordered_json json = toJson(report);
  json["output"] = out;
  if (!exportText.empty()) json["export_text"] = exportText;
  fmt::print("{}\n", json.dump(2));
  return 0;
}

}  // namespace demcrete
