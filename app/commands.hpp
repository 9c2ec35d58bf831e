#pragma once
// The subcommands of demcrete, one function each; they return the exit status.
#include <string>

namespace demcrete {

int runLaw(const std::string& config, const std::string& out);

}  // namespace demcrete
