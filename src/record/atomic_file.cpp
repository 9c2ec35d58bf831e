#include "record/atomic_file.hpp"

#include <stdexcept>
#include <system_error>

#include <fmt/format.h>
#include <unistd.h>

namespace demcrete {

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  if (target_.has_parent_path()) std::filesystem::create_directories(target_.parent_path());
  temporary_ = target_;
  temporary_ += fmt::format(".tmp{}", static_cast<long>(::getpid()));
  out_.open(temporary_, std::ios::out | std::ios::trunc | std::ios::binary);
  if (!out_) throw std::runtime_error(fmt::format("cannot write {}", temporary_.string()));
  out_.precision(17);
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ignored;
  std::filesystem::remove(temporary_, ignored);
}

void AtomicFile::close() {
  if (!out_.is_open()) return;
  out_.flush();
  if (!out_) throw std::runtime_error(fmt::format("writing {} failed", temporary_.string()));
  out_.close();
  if (!out_) throw std::runtime_error(fmt::format("writing {} failed", temporary_.string()));
}

void AtomicFile::commit() {
  close();
  std::filesystem::rename(temporary_, target_);
  committed_ = true;
}

void writeFileAtomically(const std::filesystem::path& target, const std::string& text) {
  AtomicFile file(target);
  file.stream() << text;
  file.commit();
}

}  // namespace demcrete
