#pragma once
// AtomicFile: writes to a temporary file beside the target and renames it over the target
// on commit(), so that a run that fails never destroys results already written.
#include <filesystem>
#include <fstream>
#include <string>

namespace demcrete {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();  // removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  void close();   // flush and check the temporary file; throws std::runtime_error on failure
  void commit();  // close, then rename over the target

 private:
  std::filesystem::path target_, temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

// the whole text at once
void writeFileAtomically(const std::filesystem::path& target, const std::string& text);

}  // namespace demcrete
