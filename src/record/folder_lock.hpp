#pragma once
// FolderLock: while one lives, no other FolderLock of the same folder can be taken, in this
// process or another (flock(2) on FOLDER/.lock, which holds the owner's pid). Two runs that
// shared an output folder would mix their curves, checkpoints and snapshots; the second is
// refused at once. The lock goes with the process, however it ends (kill -9 included); the
// file stays, empty of meaning once no process holds it.
#include <filesystem>
#include <stdexcept>

namespace demcrete {

class FolderBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class FolderLock {
 public:
  // FolderBusy ("FOLDER: another demcrete run is writing there (pid N)") when it is held;
  // std::runtime_error when the lock file cannot be made
  explicit FolderLock(const std::filesystem::path& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace demcrete
