// demcrete law CONFIG --out FILE.csv
#include <fmt/format.h>

#include "app/commands.hpp"
#include "record/pair_csv.hpp"
#include "setup/law_config.hpp"
#include "sim/pair_driver.hpp"

namespace demcrete {

int lawCommand(const std::string& config, const std::string& out) {
  const LawConfig c = readLawConfig(config);
  const std::vector<PairSample> samples = drivePair(c.material, c.pair, c.path);
  writePairCsv(out, samples);
  fmt::print("{{\"output\": \"{}\", \"rows\": {}, \"kind\": \"{}\"}}\n", out, samples.size(),
             c.pair.kind == PairKind::link ? "link" : "contact");
  return 0;
}

}  // namespace demcrete
