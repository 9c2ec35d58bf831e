#pragma once
// Binary sections: a file of named sections of little-endian values, each with its own
// CRC-32, so that a damaged file is refused naming the section that is damaged (the
// checkpoints of docs/RELIABILITY.md). Layout:
//
//   header:  magic (8 bytes) | version (u32) | sections (u32) | CRC-32 of those 16 bytes (u32)
//   section: name length (u8) | name | payload length (u64) | payload |
//            CRC-32 of everything before it in the section (u32)
//
// Values are written one by one (never a struct's bytes), so that a change of layout in
// memory changes nothing in the file. A reader checks every count against the bytes left
// before it allocates anything, so that no file, damaged or made up, makes it allocate more
// than the file's size. Errors are FormatError, one line naming the section.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/vec3.hpp"

namespace demcrete {

class FormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ByteWriter {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(char(v)); }
  void u32(std::uint32_t v) { put(&v, sizeof v); }
  void u64(std::uint64_t v) { put(&v, sizeof v); }
  void i64(std::int64_t v) { put(&v, sizeof v); }
  void f64(double v) { put(&v, sizeof v); }
  void flag(bool v) { u8(v ? 1 : 0); }
  void vec3(const Vec3& v) {
    f64(v.x);
    f64(v.y);
    f64(v.z);
  }
  void text(std::string_view s) {
    u64(s.size());
    bytes_.append(s);
  }
  // the number of items, then each one as `each` writes it
  template <class List, class Each>
  void list(const List& items, Each each) {
    u64(items.size());
    for (const auto& item : items) each(item);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  void put(const void* v, std::size_t n);
  std::string bytes_;
};

class ByteReader {
 public:
  ByteReader(std::string_view bytes, std::string where) : bytes_(bytes), where_(std::move(where)) {}

  std::uint8_t u8();
  std::uint32_t u32();
  std::uint64_t u64();
  std::int64_t i64();
  double f64();
  bool flag();  // 0 or 1
  Vec3 vec3() {
    const double x = f64(), y = f64();
    return {x, y, f64()};
  }
  std::string text();
  // a u8 that must be below `limit` (an enum's values); `what` names it in the error
  std::uint8_t below(std::uint8_t limit, std::string_view what);
  // a count of items that take at least `itemBytes` bytes each, refused when the bytes left
  // cannot hold that many
  std::size_t count(std::size_t itemBytes);
  // a count, then the items as `each` reads them; nothing allocated beyond the bytes left
  template <class T, class Each>
  std::vector<T> list(std::size_t itemBytes, Each each) {
    const std::size_t n = count(itemBytes);
    std::vector<T> v;
    v.reserve(n);
    for (std::size_t i = 0; i < n; ++i) v.push_back(each());
    return v;
  }
  // every byte was read
  void finish() const;
  [[noreturn]] void fail(const std::string& what) const;
  const std::string& where() const { return where_; }

 private:
  void get(void* v, std::size_t n);
  std::string_view bytes_;
  std::size_t at_ = 0;
  std::string where_;
};

// the sections of a file, in the order they are added
class SectionWriter {
 public:
  ByteWriter& add(std::string name);
  std::string file(std::string_view magic, std::uint32_t version) const;
  const std::vector<std::pair<std::string, ByteWriter>>& sections() const { return sections_; }

 private:
  std::vector<std::pair<std::string, ByteWriter>> sections_;
};

// reads a file of sections; the constructor checks the header and every section (name,
// length, checksum) in the order `names` gives, so that a damaged file is refused before any
// section is used. `checksums` false skips the CRC checks (for fuzzing what reads the
// payloads behind them).
class SectionReader {
 public:
  SectionReader(std::string_view file, std::string_view magic, std::uint32_t version,
                std::vector<std::string> names, bool checksums = true);
  // the next section's payload; `name` must be the next of `names`
  ByteReader next(std::string_view name);
  // any section's payload, out of order (what a look at one field needs)
  ByteReader section(std::string_view name) const;

 private:
  std::vector<std::string> names_;
  std::vector<std::string_view> payloads_;
  std::size_t next_ = 0;
};

}  // namespace demcrete
