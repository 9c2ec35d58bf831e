#include "setup/sample_making.hpp"

#include <chrono>
#include <optional>

#include <fmt/format.h>

#include "setup/config_reader.hpp"
#include "setup/packing.hpp"
#include "setup/sample_file.hpp"
#include "setup/sample_measures.hpp"

namespace demcrete {

MadeSample makeSample(const PackConfig& c, const std::string& importText) {
  const auto start = std::chrono::steady_clock::now();
  MadeSample made;
  PackingLog log;
  if (importText.empty()) {
    made.sample = generatePacking(c.settings, &log);
  } else {
    if (!c.generationKeys.empty())
      throw ConfigError(fmt::format(
          "pack.{}: not used with --import (the spheres come from {}); allowed with --import: "
          "box, mean_links",
          c.generationKeys.front(), importText));
    std::optional<Box> box;
    if (c.boxGiven) box = Box{{0, 0, 0}, c.settings.box};
    made.sample = importSphereText(importText, box);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  made.report = measureSample(made.sample, c.mean_links);
  made.report.source = importText.empty() ? "generated" : importText;
  made.report.generation_seconds = seconds;
  made.report.relaxation_iterations = log.iterations;
  return made;
}

}  // namespace demcrete
