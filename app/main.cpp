// demcrete: the command line. Each subcommand reads its config, runs, and writes its
// outputs atomically; any error is one line on stderr and exit status 2.
#include <cstdio>
#include <exception>
#include <string>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "setup/config_reader.hpp"

int main(int argc, char** argv) {
  CLI::App app{"demcrete: discrete element simulation of concrete under extreme confinement"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(DEMCRETE_VERSION));

  std::string lawConfig, lawOut;
  CLI::App* law = app.add_subcommand(
      "law", "drive two spheres through a path of relative motions; write the law's response");
  law->add_option("config", lawConfig, "law config (TOML: [material], [pair], [[path]])")
      ->required();
  law->add_option("--out", lawOut, "output CSV file")->required();

  CLI11_PARSE(app, argc, argv);
  try {
    if (law->parsed()) return demcrete::runLaw(lawConfig, lawOut);
  } catch (const demcrete::ConfigError& e) {
    std::fprintf(stderr, "demcrete: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "demcrete: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
