#include "record/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <system_error>

#include <fmt/format.h>

namespace demcrete {

namespace {

std::string reason(int error) { return std::error_code(error, std::generic_category()).message(); }

// the pid the holder wrote, or "" while it has not written it yet
std::string holderOf(int fd) {
  char buffer[32] = {};
  const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
  std::string pid = n > 0 ? std::string(buffer, std::size_t(n)) : "";
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid;
}

}  // namespace

FolderLock::FolderLock(const std::filesystem::path& folder) {
  const std::filesystem::path file = folder / ".lock";
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw std::runtime_error(
        fmt::format("{}: cannot make the lock file: {}", file.string(), reason(errno)));
  while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    if (error == EINTR) continue;
    const std::string pid = error == EWOULDBLOCK ? holderOf(fd_) : "";
    ::close(fd_);
    fd_ = -1;
    if (error != EWOULDBLOCK)
      throw std::runtime_error(fmt::format("{}: cannot lock it: {}", file.string(), reason(error)));
    throw FolderBusy(fmt::format("{}: another demcrete run is writing there{}", folder.string(),
                                 pid.empty() ? "" : fmt::format(" (pid {})", pid)));
  }
  // the holder's pid, for the message of a run refused (the lock holds without it)
  const std::string pid = fmt::format("{}\n", long(::getpid()));
  const bool noted =
      ::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, pid.data(), pid.size(), 0) == ssize_t(pid.size());
  static_cast<void>(noted);
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace demcrete
