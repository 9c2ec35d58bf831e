#include "core/build_info.hpp"

#include "core/ranks.hpp"

#include "core/build_values.hpp"

namespace demcrete {

const BuildInfo& buildInfo() {
  static const BuildInfo info = [] {
    BuildInfo b;
    b.version = buildVersion;
    b.commit = buildCommit();
    b.compiler = buildCompiler;
    b.buildType = buildType;
    // the link loop's lanes are compiled on x86-64 only (sim/lanes_avx2.cpp, lanes_avx512.cpp)
    b.simdPaths = {"scalar"};
#if defined(__x86_64__)
    b.simdPaths.push_back("avx2");
    b.simdPaths.push_back("avx512");
#endif
    return b;
  }();
  return info;
}

std::string buildInfoText() {
  const BuildInfo& b = buildInfo();
  std::string paths;
  for (const std::string& p : b.simdPaths) paths += (paths.empty() ? "" : " ") + p;
  return "demcrete " + b.version + "\ncommit: " + b.commit + "\ncompiler: " + b.compiler +
         "\nbuild type: " + b.buildType + "\nsimd paths: " + paths +
         "\nmpi: " + (buildHasMpi() ? "yes" : "no");
}

}  // namespace demcrete
