// Every config in examples/ reads without an error, by its kind: a law driver config
// ([pair]), a campaign ([[test]], its own or tests_from's: each test's protocol, inline or
// from protocol_from), a
// calibration ([targets]), a run config ([protocol]), a pack config ([pack] alone), a
// material file ([material] alone) or a targets file ([elastic]). An example broken by a
// change of the config format fails here, before anyone runs it.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>

#include "calibrate/calibration_config.hpp"
#include "setup/config_reader.hpp"
#include "setup/confinement_config.hpp"
#include "setup/law_config.hpp"
#include "setup/material_config.hpp"
#include "setup/pack_config.hpp"
#include "setup/protocol_config.hpp"
#include "setup/run_config.hpp"

namespace demcrete {
namespace {

namespace fs = std::filesystem;

// reads one example; returns its kind
std::string readExample(const fs::path& file) {
  const toml::table t = parseConfigFile(file.string());
  if (t.contains("pair")) {
    readLawConfig(file.string());
    return "law";
  }
  // a campaign's tests: another campaign file's (tests_from), then its own
  toml::array tests;
  if (const auto* from = t["tests_from"].as_string())
    tests = *parseConfigFile((file.parent_path() / from->get()).string())["test"].as_array();
  if (const toml::array* own = t["test"].as_array())
    for (const toml::node& node : *own) tests.push_back(node);
  if (!tests.empty()) {
    for (const toml::node& node : tests) {
      const toml::table& test = *node.as_table();
      if (const auto* from = test.get("protocol_from"))
        readRunConfig(file.parent_path() / from->value_or(std::string()));
      else
        readProtocolTable(test["protocol"].as_table());
      // a specimen of its own (examples/cylinder/campaign.toml)
      if (const toml::table* pack = test["pack"].as_table()) readPackTable(pack);
      if (const toml::table* m = test["material"].as_table()) {
        const toml::table material = expandMaterialTable(m, file.parent_path());
        readMaterial(&material);
      }
      readSpecimenTable(test["specimen"].as_table());
    }
    return "campaign";
  }
  // a calibration, or the truth of `demcrete targets` ([pack] or [sample] and [material]);
  // a targets file made by `demcrete targets` is not there before it runs
  const bool truth = !t.contains("protocol") && t.contains("material") &&
                     (t.contains("pack") || t.contains("sample"));
  if (t.contains("targets") || truth) {
    const auto* made = t["targets"]["file"].as_string();
    if (made && made->get().find("out/") != std::string::npos) return "calibration on made targets";
    readCalibrationConfig(file);
    return "calibration";
  }
  if (t.contains("protocol")) {
    readRunConfig(file);
    return "run";
  }
  if (t.contains("pack")) {
    readPackConfig(file.string());
    return "pack";
  }
  if (t.contains("elastic")) return "targets";
  readMaterial(t["material"].as_table());
  return "material";
}

TEST(Examples, EveryConfigReads) {
  std::map<std::string, int> kinds;
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(DEMCRETE_SOURCE_DIR) / "examples")) {
    if (entry.path().extension() != ".toml") continue;
    try {
      ++kinds[readExample(entry.path())];
    } catch (const std::exception& e) {
      ADD_FAILURE() << entry.path() << ": " << e.what();
    }
  }
  for (const auto& [kind, n] : kinds) std::printf("%d %s configs\n", n, kind.c_str());
  EXPECT_GE(kinds["run"], 18);
  EXPECT_EQ(kinds["campaign"], 7);
  EXPECT_GE(kinds["calibration"], 2);
  EXPECT_EQ(kinds["law"], 3);
}

}  // namespace
}  // namespace demcrete
