#include "record/durable_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <fmt/format.h>

#include "core/hash.hpp"

namespace demcrete {

namespace {

namespace fs = std::filesystem;

std::string reason() { return std::error_code(errno, std::generic_category()).message(); }

[[noreturn]] void fail(const fs::path& file, const std::string& what) {
  throw std::runtime_error(fmt::format("{}: {}", file.string(), what));
}

bool faultAt(const char* point) {
  const char* fault = std::getenv("DEMCRETE_CHECKPOINT_FAULT");
  return fault && std::strcmp(fault, point) == 0;
}

// DEMCRETE_CHECKPOINT_FAULT=point: the process dies here, as under kill -9
void faultPoint(const char* point) {
  if (faultAt(point)) ::raise(SIGKILL);
}

void writeAll(int fd, std::string_view bytes, const fs::path& file) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(file, fmt::format("write failed: {}", reason()));
    }
    bytes.remove_prefix(std::size_t(n));
  }
}

}  // namespace

void syncFolder(const fs::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) fail(folder, fmt::format("cannot open the folder to sync it: {}", reason()));
  const int rc = ::fsync(fd);
  const std::string why = rc != 0 ? reason() : "";
  ::close(fd);
  if (rc != 0) fail(folder, fmt::format("fsync of the folder failed: {}", why));
}

void syncFile(const fs::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(file, fmt::format("cannot open it to sync it: {}", reason()));
  const int rc = ::fsync(fd);
  const std::string why = rc != 0 ? reason() : "";
  ::close(fd);
  if (rc != 0) fail(file, fmt::format("fsync failed: {}", why));
}

fs::path previousOf(const fs::path& target) {
  fs::path p = target;
  p += ".previous";
  return p;
}

namespace {

// the bytes into the open temporary, small pieces gathered into a buffer of a megabyte, large
// ones written as they come; the fault point `write` falls when exactly half of `size` is in
// the file
class TemporarySink final : public ByteSink {
 public:
  static constexpr std::size_t bufferBytes = std::size_t(1) << 20;
  TemporarySink(int fd, const fs::path& file, std::uint64_t size)
      : fd_(fd), file_(file), size_(size) {}
  void write(std::string_view bytes) override {
    while (!bytes.empty()) {
      std::size_t n = bytes.size();
      if (!halfway_ && accepted_ + n >= size_ / 2) n = std::size_t(size_ / 2 - accepted_);
      // a large piece goes straight to the file, a small one to the buffer
      if (n >= bufferBytes) {
        flush();
        writeAll(fd_, bytes.substr(0, n), file_);
      } else {
        buffer_.append(bytes.substr(0, n));
      }
      accepted_ += n;
      bytes.remove_prefix(n);
      if (!halfway_ && accepted_ == size_ / 2) half();
      if (buffer_.size() >= bufferBytes) flush();
    }
  }
  void finish() {
    if (!halfway_) half();
    flush();
    if (accepted_ != size_)
      throw std::logic_error(
          fmt::format("{}: {} bytes written, {} announced", file_.string(), accepted_, size_));
  }

 private:
  void flush() {
    writeAll(fd_, buffer_, file_);
    buffer_.clear();
  }
  void half() {
    flush();
    halfway_ = true;
    faultPoint("write");
  }
  int fd_;
  const fs::path& file_;
  std::uint64_t size_, accepted_ = 0;
  bool halfway_ = false;
  std::string buffer_;
};

}  // namespace

void replaceKeepingPrevious(const fs::path& target, std::string_view bytes) {
  replaceKeepingPrevious(target, bytes.size(), [&](ByteSink& out) { out.write(bytes); });
}

void replaceKeepingPrevious(const fs::path& target, std::uint64_t size,
                            const std::function<void(ByteSink&)>& write) {
  fs::path temporary = target;
  temporary += fmt::format(".tmp{}", long(::getpid()));
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(temporary, fmt::format("cannot create it: {}", reason()));
  faultPoint("open");
  // the bytes, synced, in the temporary; on any failure it goes and the target stays
  try {
    TemporarySink sink(fd, temporary, size);
    write(sink);
    sink.finish();
    faultPoint("fsync");
    if (::fsync(fd) != 0) fail(temporary, fmt::format("fsync failed: {}", reason()));
    const int rc = ::close(fd);
    if (rc != 0) fail(temporary, fmt::format("close failed: {}", reason()));
  } catch (...) {
    ::close(fd);
    ::unlink(temporary.c_str());
    throw;
  }
  faultPoint("rename-previous");
  // the target becomes the previous one, the temporary the target
  std::error_code error;
  if (fs::exists(target, error)) {
    fs::rename(target, previousOf(target), error);
    if (error) {
      ::unlink(temporary.c_str());
      fail(target, fmt::format("cannot rename it to {}: {}", previousOf(target).filename().string(),
                               error.message()));
    }
  }
  faultPoint("rename");
  // (rename-fails: a failure injected here, for the tests)
  if (faultAt("rename-fails"))
    error = std::make_error_code(std::errc::io_error);
  else
    fs::rename(temporary, target, error);
  if (error) {
    ::unlink(temporary.c_str());
    const bool moved = fs::exists(previousOf(target));
    fail(target,
         fmt::format("cannot rename {} to it: {}{}", temporary.filename().string(), error.message(),
                     moved ? fmt::format("; the one before is now {}",
                                         previousOf(target).filename().string())
                           : ""));
  }
  faultPoint("folder");
  syncFolder(target.parent_path());
}

std::string readWholeFile(const fs::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(file, fmt::format("cannot open: {}", reason()));
  std::string bytes;
  char buffer[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string why = reason();
      ::close(fd);
      fail(file, fmt::format("read failed: {}", why));
    }
    if (n == 0) break;
    bytes.append(buffer, std::size_t(n));
  }
  ::close(fd);
  return bytes;
}

void checkWritableFolder(const fs::path& folder) {
  std::error_code error;
  fs::create_directories(folder, error);
  if (error) fail(folder, fmt::format("cannot make the folder: {}", error.message()));
  fs::path probe = folder / fmt::format(".write-check.tmp{}", long(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(folder, fmt::format("cannot write there: {}", reason()));
  const bool written = ::write(fd, "x", 1) == 1;
  const std::string why = written ? "" : reason();
  ::close(fd);
  ::unlink(probe.c_str());
  if (!written) fail(folder, fmt::format("cannot write there: {}", why));
}

AppendFile::~AppendFile() { close(); }

AppendFile::AppendFile(AppendFile&& other) noexcept
    : path_(std::move(other.path_)),
      fd_(std::exchange(other.fd_, -1)),
      length_(other.length_),
      hash_(other.hash_) {}

AppendFile& AppendFile::operator=(AppendFile&& other) noexcept {
  if (this != &other) {
    close();
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
    length_ = other.length_;
    hash_ = other.hash_;
  }
  return *this;
}

AppendFile AppendFile::create(const fs::path& file) {
  AppendFile f;
  f.path_ = file;
  f.fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (f.fd_ < 0) fail(file, fmt::format("cannot create it: {}", reason()));
  f.hash_ = fnvOffset;
  return f;
}

namespace {

// the file's first `length` bytes must hash to `hash`
void checkStart(int fd, const fs::path& file, std::uint64_t length, std::uint64_t hash) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) fail(file, fmt::format("cannot stat it: {}", reason()));
  if (std::uint64_t(st.st_size) < length)
    fail(file, fmt::format("{} bytes, fewer than the {} it had at the checkpoint: it was cut since",
                           st.st_size, length));
  // the bytes up to the checkpoint's length must be those the checkpoint saw
  std::uint64_t h = fnvOffset, done = 0;
  char buffer[1 << 16];
  while (done < length) {
    const std::size_t want = std::size_t(std::min<std::uint64_t>(sizeof buffer, length - done));
    const ssize_t n = ::pread(fd, buffer, want, off_t(done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(file, fmt::format("read failed: {}", n < 0 ? reason() : "end of file"));
    h = fnv1a(std::string_view(buffer, std::size_t(n)), h);
    done += std::uint64_t(n);
  }
  if (h != hash)
    fail(file,
         fmt::format("its first {} bytes are not those of the checkpoint: it was changed since",
                     length));
}

}  // namespace

void AppendFile::check(const fs::path& file, std::uint64_t length, std::uint64_t hash) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(file, fmt::format("cannot open it: {}", reason()));
  try {
    checkStart(fd, file, length, hash);
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
}

AppendFile AppendFile::resume(const fs::path& file, std::uint64_t length, std::uint64_t hash) {
  AppendFile f;
  f.path_ = file;
  f.fd_ = ::open(file.c_str(), O_RDWR | O_APPEND | O_CLOEXEC);
  if (f.fd_ < 0) fail(file, fmt::format("cannot open it to continue it: {}", reason()));
  checkStart(f.fd_, file, length, hash);
  if (::ftruncate(f.fd_, off_t(length)) != 0)
    fail(file, fmt::format("cannot cut it back to {} bytes: {}", length, reason()));
  f.length_ = length;
  f.hash_ = hash;
  return f;
}

void AppendFile::append(std::string_view bytes) {
  writeAll(fd_, bytes, path_);
  length_ += bytes.size();
  hash_ = fnv1a(bytes, hash_);
}

void AppendFile::sync() {
  if (fd_ >= 0 && ::fsync(fd_) != 0) fail(path_, fmt::format("fsync failed: {}", reason()));
}

void AppendFile::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

}  // namespace demcrete
