#pragma once
// ByteSink: where bytes go as they are written, a piece at a time (a file, a hash, a
// string), so that a large state is never held whole in memory a second time: a checkpoint
// and the state hash stream through one (record/binary_sections.hpp).
#include <cstdint>
#include <string>
#include <string_view>

#include "core/hash.hpp"

namespace demcrete {

class ByteSink {
 public:
  virtual ~ByteSink() = default;
  virtual void write(std::string_view bytes) = 0;
};

// the bytes kept in a string
class StringSink final : public ByteSink {
 public:
  void write(std::string_view bytes) override { bytes_.append(bytes); }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

// only the bytes' 64-bit FNV-1a hash, continued piece by piece
class HashSink final : public ByteSink {
 public:
  void write(std::string_view bytes) override { hash_ = fnv1a(bytes, hash_); }
  std::uint64_t hash() const { return hash_; }

 private:
  std::uint64_t hash_ = fnvOffset;
};

}  // namespace demcrete
