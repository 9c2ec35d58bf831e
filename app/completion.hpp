#pragma once
// The bash completion of the command line, written from the parser itself (its commands,
// their options, and what each takes), so that it cannot drift from the options.
#include <string>

namespace CLI {
class App;
}

namespace demcrete {

// a bash script that completes `demcrete`: the commands, each one's options, config files
// (*.toml) for a config, folders for a folder, files for other values
std::string bashCompletion(const CLI::App& app);

}  // namespace demcrete
