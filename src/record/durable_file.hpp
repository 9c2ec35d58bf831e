#pragma once
// Durable files: a file replaced so that a crash, a kill or a full disk at any moment leaves
// a whole file behind (a checkpoint), and a file that grows by appends that each reach the
// kernel at once, so that a killed process keeps everything it appended (curve.csv).
//
// replaceKeepingPrevious(target, bytes or a writer): the bytes go to a temporary file beside the
// target (TARGET.tmpPID), which is fsynced; then the target is renamed to TARGET.previous, the
// temporary to the target, and the folder is fsynced. Any failure (a full disk, a file size
// limit, an unwritable folder) removes the temporary and throws, the target and its previous
// one as they were. Killed in between, the target is whole, or, between the two renames,
// only TARGET.previous is there.
//
// Fault injection for the tests: DEMCRETE_CHECKPOINT_FAULT=POINT kills the process with
// SIGKILL at that point of replaceKeepingPrevious: `open` (the temporary created, empty),
// `write` (half of it written), `fsync` (all written, not synced), `rename-previous` (synced,
// nothing renamed), `rename` (the target moved to .previous, the new one not yet in place),
// `folder` (both renamed, the folder not synced). `rename-fails` makes the second rename fail
// with an I/O error instead (the target moved to .previous, the error says so).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "record/byte_sink.hpp"

namespace demcrete {

std::filesystem::path previousOf(const std::filesystem::path& target);

// throws std::runtime_error naming the file and the system's reason
void replaceKeepingPrevious(const std::filesystem::path& target, std::string_view bytes);
// the same with the bytes streamed: `write` writes exactly `size` bytes to the sink it is
// given (a logic error otherwise), which passes them on to the file a megabyte at a time
void replaceKeepingPrevious(const std::filesystem::path& target, std::uint64_t size,
                            const std::function<void(ByteSink&)>& write);

// fsync of a file already written (its bytes survive a power cut) and of a folder (its
// entries do); std::runtime_error naming it
void syncFile(const std::filesystem::path& file);
void syncFolder(const std::filesystem::path& folder);

// the whole file's bytes; throws std::runtime_error when it cannot be read
std::string readWholeFile(const std::filesystem::path& file);

// the folder made where missing, and a file created in it and removed: throws
// std::runtime_error with the system's reason when it cannot be written
void checkWritableFolder(const std::filesystem::path& folder);

// a file written by appends, each one write(2) (nothing buffered in the process), with its
// length and a running FNV-1a hash of its bytes, so that a resumed run can check it and cut
// it back to what it held at a checkpoint
class AppendFile {
 public:
  AppendFile() = default;
  ~AppendFile();
  AppendFile(AppendFile&& other) noexcept;
  AppendFile& operator=(AppendFile&& other) noexcept;
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;

  // a new, empty file (an old one is truncated)
  static AppendFile create(const std::filesystem::path& file);
  // an existing file cut back to its first `length` bytes, which must hash to `hash`: the
  // error says when it is shorter or when those bytes changed
  static AppendFile resume(const std::filesystem::path& file, std::uint64_t length,
                           std::uint64_t hash);
  // whether resume would take it, the file left as it is: the same errors
  static void check(const std::filesystem::path& file, std::uint64_t length, std::uint64_t hash);

  void append(std::string_view bytes);  // throws std::runtime_error naming the file
  void sync();                          // fsync: what was appended survives a power cut
  void close();
  std::uint64_t length() const { return length_; }
  std::uint64_t hash() const { return hash_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::uint64_t length_ = 0, hash_ = 0;
};

}  // namespace demcrete
