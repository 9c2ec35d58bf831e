#pragma once
// Where the library's commands say what they are doing (a line at a time): the CLI prints
// the lines on stderr, another front end may keep or show them elsewhere.
#include <cstdio>
#include <functional>
#include <string>

namespace demcrete {

using MessageLog = std::function<void(const std::string&)>;

inline void logToStderr(const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); }

}  // namespace demcrete
