#pragma once
// What made this build: the version, the git commit of the source, the compiler and the SIMD
// paths compiled in. `demcrete --version` prints it, every summary.json records it and the
// Python module gives it as demcrete.build, so that a result says which code made it.
#include <string>
#include <vector>

namespace demcrete {

struct BuildInfo {
  std::string version;    // the project's version (CMakeLists.txt)
  std::string commit;     // the git commit, "-dirty" after it when files differed; or "unknown"
  std::string compiler;   // e.g. "GNU 12.2.0"
  std::string buildType;  // e.g. "Release"
  std::vector<std::string> simdPaths;  // the link loop's builds in this binary, slowest first
};

const BuildInfo& buildInfo();

// the record as `demcrete --version` prints it: "demcrete VERSION" on its first line, then
// one "key: value" line per field
std::string buildInfoText();

}  // namespace demcrete
