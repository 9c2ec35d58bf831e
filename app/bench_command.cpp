// demcrete bench: the bench (protocol/bench.hpp) with the command's options; its report as
// JSON on stdout.
#include <cstdio>

#include "app/commands.hpp"

namespace demcrete {

int benchCommand(const BenchSettings& settings) {
  std::printf("%s\n", runBench(settings).dump(2).c_str());
  return 0;
}

}  // namespace demcrete
