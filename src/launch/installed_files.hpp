#pragma once
// Where demcrete's own files are, found from the file that holds this code (the demcrete
// executable, a test program, or the Python module's shared object), never through a path
// compiled in, so that an installed demcrete runs from anywhere and a moved one still finds
// its files. The prefix is the nearest of that file's folder and the four above it that
// holds share/demcrete/scripts/plot_run.py:
//   installed:  PREFIX/bin/demcrete, PREFIX/lib/python3/dist-packages/demcrete/_demcrete*.so,
//               PREFIX/share/demcrete/scripts, PREFIX/share/demcrete/examples
//   build tree: build/release/demcrete, build/release/python/demcrete/_demcrete*.so, and the
//               links CMake makes: build/release/bin/demcrete -> ../demcrete,
//               build/release/share/demcrete/scripts -> the source's scripts/
#include <filesystem>
#include <optional>

namespace demcrete {

// the executable or shared object that holds the library's code (its real path)
std::filesystem::path codeFile();

// true when that is the process's own executable (not a module loaded into another)
bool codeIsExecutable();

// the prefix above codeFile(), or none when no folder near it holds demcrete's scripts
std::optional<std::filesystem::path> installPrefix();

// the plot and report scripts: $DEMCRETE_SCRIPTS when set, else PREFIX/share/demcrete/scripts;
// throws std::runtime_error saying where it looked when neither is there
std::filesystem::path scriptsFolder();

}  // namespace demcrete
