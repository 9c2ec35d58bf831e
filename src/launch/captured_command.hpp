#pragma once
// Short commands whose output demcrete reads (Slurm's sbatch, scontrol, scancel): run with
// posix_spawnp (looked up on PATH), stdin from /dev/null, stdout and stderr captured.
#include <string>
#include <vector>

namespace demcrete {

struct CapturedOutput {
  int status = 127;  // exit status (128 + signal; 127: not started)
  std::string out, err;
};

// runs args[0] (a name on PATH or a path) with its arguments until it ends
CapturedOutput captureCommand(const std::vector<std::string>& args);

// whether `program` is an executable file on PATH
bool onPath(const std::string& program);

// the first line of a command's stderr, or else of its stdout, without the newline
std::string firstLine(const CapturedOutput& o);

}  // namespace demcrete
