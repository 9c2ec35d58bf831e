#pragma once
// Helpers of the config tests: write a config to a temporary file, and check that reading
// one fails with a single-line ConfigError containing the expected words.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "setup/config_reader.hpp"

namespace demcrete::test {

inline std::string writeConfig(const std::string& text) {
  static int counter = 0;
  const auto file = std::filesystem::temp_directory_path() /
                    ("demcrete_config_test_" + std::to_string(::getpid()) + "_" +
                     std::to_string(counter++) + ".toml");
  std::ofstream(file) << text;
  return file.string();
}

// the ConfigError message of read(), or "" when it reads
template <class Read>
std::string errorOf(Read read) {
  try {
    read();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

inline void expectMessage(const std::string& message, const std::string& input,
                          const std::vector<std::string>& parts) {
  ASSERT_FALSE(message.empty()) << "accepted:\n" << input;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  for (const std::string& part : parts) EXPECT_NE(message.find(part), std::string::npos) << message;
}

}  // namespace demcrete::test
