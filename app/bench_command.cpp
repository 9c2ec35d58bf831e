// demcrete bench: the bench (protocol/bench.hpp) with the command's options; its report as
// JSON on stdout.
#include <cstdio>

#include "app/commands.hpp"
#include "core/ranks.hpp"

namespace demcrete {

int benchCommand(const BenchSettings& settings) {
  const nlohmann::json report = runBench(settings);
  if (Ranks::world().root()) std::printf("%s\n", report.dump(2).c_str());
  return 0;
}

}  // namespace demcrete
