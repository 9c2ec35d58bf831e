// demcrete pack [CONFIG.toml] --out SAMPLE [--export-text FILE.txt] [--import FILE.txt]:
// the sample (setup/sample_making.hpp), written, and its report printed as JSON
#include <fmt/format.h>

#include "app/commands.hpp"
#include "setup/pack_config.hpp"
#include "setup/sample_file.hpp"
#include "setup/sample_making.hpp"

namespace demcrete {

int packCommand(const std::string& config, const std::string& out, const std::string& exportText,
                const std::string& importText) {
  // made and measured before anything is written: a failed run leaves earlier outputs
  const MadeSample made = makeSample(readPackConfig(config), importText);
  writeSample(out, made.sample);
  if (!exportText.empty()) exportSphereText(exportText, made.sample);
  nlohmann::ordered_json json = toJson(made.report);
  json["output"] = out;
  if (!exportText.empty()) json["export_text"] = exportText;
  fmt::print("{}\n", json.dump(2));
  return 0;
}

}  // namespace demcrete
