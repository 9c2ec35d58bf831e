// Where demcrete finds its own files: a test program in BUILD/tests finds BUILD as its prefix
// (CMake lays the build tree out as an installed prefix), the scripts there, the override of
// DEMCRETE_SCRIPTS, and the build record it reports.
#include <stdlib.h>

#include <filesystem>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "core/build_info.hpp"
#include "launch/installed_files.hpp"

namespace demcrete {
namespace {

namespace fs = std::filesystem;

TEST(InstalledFiles, TheBuildTreeIsThePrefixOfItsTestPrograms) {
  ASSERT_TRUE(codeIsExecutable());
  EXPECT_EQ(codeFile(), fs::read_symlink("/proc/self/exe"));
  const std::optional<fs::path> prefix = installPrefix();
  ASSERT_TRUE(prefix.has_value());
  // tests/CMakeLists.txt puts this program in BUILD/tests
  EXPECT_EQ(*prefix, codeFile().parent_path().parent_path());
  EXPECT_TRUE(fs::is_regular_file(*prefix / "bin/demcrete"));
}

TEST(InstalledFiles, TheScriptsAreThePrefixsUnlessTheEnvironmentNamesOthers) {
  unsetenv("DEMCRETE_SCRIPTS");
  const fs::path found = scriptsFolder();
  EXPECT_EQ(found, *installPrefix() / "share/demcrete/scripts");
  EXPECT_TRUE(fs::is_regular_file(found / "plot_run.py"));
  EXPECT_TRUE(fs::is_regular_file(found / "report.py"));
  setenv("DEMCRETE_SCRIPTS", "/some/where/else", 1);
  EXPECT_EQ(scriptsFolder(), fs::path("/some/where/else"));
  unsetenv("DEMCRETE_SCRIPTS");
}

TEST(BuildInfo, TheRecordNamesVersionCommitCompilerAndPaths) {
  const BuildInfo& b = buildInfo();
  EXPECT_TRUE(std::regex_match(b.version, std::regex(R"(\d+\.\d+\.\d+)"))) << b.version;
  EXPECT_TRUE(std::regex_match(b.commit, std::regex(R"(unknown|[0-9a-f]{12}(-dirty)?)")))
      << b.commit;
  EXPECT_FALSE(b.compiler.empty());
  ASSERT_FALSE(b.simdPaths.empty());
  EXPECT_EQ(b.simdPaths.front(), "scalar");
  const std::string text = buildInfoText();
  EXPECT_EQ(text.substr(0, text.find('\n')), "demcrete " + b.version);
  EXPECT_NE(text.find("\ncommit: " + b.commit + "\n"), std::string::npos) << text;
}

}  // namespace
}  // namespace demcrete
