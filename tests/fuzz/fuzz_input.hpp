#pragma once
// What the fuzz targets share: an input as text, and as a file (a memfd, so that readers
// that take a path read it without touching the disk).
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace demcrete::fuzz {

inline std::string_view text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// the path of a file holding these bytes (the same file, rewritten, at every call)
inline std::string asFile(const std::uint8_t* data, std::size_t size) {
  static const int fd = memfd_create("demcrete-fuzz", 0);
  if (ftruncate(fd, 0) != 0) return "/nonexistent";
  for (std::size_t done = 0; done < size;) {
    const ssize_t n = pwrite(fd, data + done, size - done, off_t(done));
    if (n <= 0) return "/nonexistent";
    done += std::size_t(n);
  }
  return "/proc/self/fd/" + std::to_string(fd);
}

}  // namespace demcrete::fuzz
