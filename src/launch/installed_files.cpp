#include "launch/installed_files.hpp"

#include <link.h>

#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace demcrete {

namespace {

namespace fs = std::filesystem;

// the loaded object (the executable or a shared module) whose code holds `address`
struct CodeSearch {
  std::uintptr_t address = 0;
  std::string file;
  bool found = false;
};

int findCode(dl_phdr_info* info, std::size_t, void* data) {
  auto* search = static_cast<CodeSearch*>(data);
  for (int k = 0; k < info->dlpi_phnum; ++k) {
    const ElfW(Phdr)& segment = info->dlpi_phdr[k];
    if (segment.p_type != PT_LOAD) continue;
    const std::uintptr_t lo = info->dlpi_addr + segment.p_vaddr;
    if (search->address >= lo && search->address < lo + segment.p_memsz) {
      search->file = info->dlpi_name ? info->dlpi_name : "";
      search->found = true;
      return 1;
    }
  }
  return 0;
}

struct Code {
  fs::path file;
  bool executable = false;
};

// found once: a module's name may be relative to the folder current when it was loaded
const Code& code() {
  static const Code found = [] {
    CodeSearch search;
    search.address = reinterpret_cast<std::uintptr_t>(&findCode);
    dl_iterate_phdr(findCode, &search);
    Code c;
    // the executable itself has no name in the list
    c.executable = !search.found || search.file.empty();
    std::error_code error;
    c.file = c.executable ? fs::read_symlink("/proc/self/exe", error)
                          : fs::weakly_canonical(search.file, error);
    if (error) c.file = c.executable ? fs::path("/proc/self/exe") : fs::path(search.file);
    return c;
  }();
  return found;
}

const char* const scriptMark = "share/demcrete/scripts/plot_run.py";

}  // namespace

fs::path codeFile() { return code().file; }

bool codeIsExecutable() { return code().executable; }

std::optional<fs::path> installPrefix() {
  fs::path folder = codeFile().parent_path();
  for (int up = 0; up <= 4 && !folder.empty(); ++up) {
    std::error_code error;
    if (fs::is_regular_file(folder / scriptMark, error)) return folder;
    if (folder == folder.root_path()) break;
    folder = folder.parent_path();
  }
  return std::nullopt;
}

fs::path scriptsFolder() {
  if (const char* dir = std::getenv("DEMCRETE_SCRIPTS"); dir && *dir) return dir;
  if (const std::optional<fs::path> prefix = installPrefix())
    return *prefix / "share/demcrete/scripts";
  throw std::runtime_error(
      fmt::format("cannot find demcrete's scripts: no {} in the four folders above {}; allowed: "
                  "an installed demcrete, a build tree, or DEMCRETE_SCRIPTS naming the folder",
                  scriptMark, codeFile().string()));
}

}  // namespace demcrete
