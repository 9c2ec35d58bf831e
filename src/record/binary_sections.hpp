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
//
// Both ways stream: a writer hands its sections to a sink as they are written (a file, the
// state hash) and a reader takes a file a window at a time, so that a checkpoint or a hash
// of 10^8 spheres never holds the state a second time in memory.
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/vec3.hpp"
#include "record/byte_sink.hpp"

namespace demcrete {

class FormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// where sections go as they are written: a name, its payload in pieces, its end
class SectionSink {
 public:
  virtual ~SectionSink() = default;
  virtual void begin(std::string_view name) = 0;
  virtual void payload(std::string_view bytes) = 0;
  virtual void end() = 0;
};

// a section's payload, value by value: kept whole in memory, or streamed to a SectionSink
// in pieces of flushBytes (so that a large state is never held twice)
class ByteWriter {
 public:
  static constexpr std::size_t flushBytes = std::size_t(1) << 16;

  ByteWriter() = default;
  explicit ByteWriter(SectionSink* sink) : sink_(sink) {}

  void u8(std::uint8_t v) { put(&v, sizeof v); }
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
    put(s.data(), s.size());
  }
  // bytes another writer wrote, as they are
  void raw(std::string_view bytes) { put(bytes.data(), bytes.size()); }
  // the number of items, then each one as `each` writes it
  template <class List, class Each>
  void list(const List& items, Each each) {
    u64(items.size());
    for (const auto& item : items) each(item);
  }
  // kept in memory: the whole payload
  const std::string& bytes() const { return bytes_; }
  // streamed: what is left goes to the sink and the section ends; a value written after it
  // is a logic error (a reference kept past the next section's add)
  void close();

 private:
  void put(const void* v, std::size_t n);
  std::string bytes_;
  SectionSink* sink_ = nullptr;
  bool closed_ = false;
};

// the sections of a file, in the order they are added: kept in memory (file()), or streamed
// to a SectionSink, where each add ends the section before it and finish() the last one
class SectionWriter {
 public:
  SectionWriter() = default;
  explicit SectionWriter(SectionSink& sink) : sink_(&sink) {}
  ByteWriter& add(std::string name);
  void finish();
  // kept in memory: the file's bytes
  std::string file(std::string_view magic, std::uint32_t version) const;

 private:
  std::deque<std::pair<std::string, ByteWriter>> sections_;  // a deque: add keeps references
  SectionSink* sink_ = nullptr;
};

// A file of sections streamed, never whole in memory: `write` adds the sections; it is called
// twice, once to measure them (measureSections) and once to write them with the lengths
// measured ahead of each payload (writeSectionFile), and it must write the same bytes both
// times (a state that does not change in between); writeSectionFile throws std::logic_error
// when it did not.
using WriteSections = std::function<void(SectionWriter&)>;
struct SectionLayout {
  std::vector<std::string> names;
  std::vector<std::uint64_t> lengths;  // each payload's bytes
  std::uint64_t fileBytes = 0;         // the whole file's, header and framing included
};
SectionLayout measureSections(const WriteSections& write);
void writeSectionFile(ByteSink& out, std::string_view magic, std::uint32_t version,
                      const SectionLayout& layout, const WriteSections& write);

// random access to a file's bytes: in memory, or read from the file as needed
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  virtual std::uint64_t size() const = 0;
  // `n` bytes from `offset` (offset + n <= size()): a view of the source's own memory, or of
  // `scratch` filled with them
  virtual std::string_view read(std::uint64_t offset, std::size_t n,
                                std::string& scratch) const = 0;
  // how many bytes a reader takes at a time
  virtual std::size_t window() const = 0;
};

// a section's payload, value by value, from memory or from a ByteSource a window at a time
class ByteReader {
 public:
  ByteReader(std::string_view bytes, std::string where);
  ByteReader(const ByteSource& source, std::uint64_t offset, std::uint64_t length,
             std::string where);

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
  void refill();
  std::string_view window() const { return inBuffer_ ? std::string_view(buffer_) : window_; }
  std::uint64_t left() const { return window().size() - at_ + (length_ - taken_); }
  std::uint64_t position() const { return taken_ - window().size() + at_; }

  const ByteSource* source_ = nullptr;     // null: all of it in window_
  std::uint64_t offset_ = 0, length_ = 0;  // the payload in the source
  std::uint64_t taken_ = 0;                // its bytes taken into windows so far
  std::string_view window_;                // the window, when in the source's memory
  std::string buffer_;                     // the window, when read into it
  bool inBuffer_ = false;
  std::size_t at_ = 0;  // within the window
  std::string where_;
};

// reads a file of sections, in memory or from a file a window at a time (never whole); the
// constructor checks the header and every section (name, length, checksum) in the order
// `names` gives, so that a damaged file is refused before any section is used. `checksums`
// false skips the CRC checks (for fuzzing what reads the payloads behind them). A file that
// cannot be opened or read throws std::runtime_error naming it.
class SectionReader {
 public:
  SectionReader(std::string_view file, std::string_view magic, std::uint32_t version,
                std::vector<std::string> names, bool checksums = true);
  static SectionReader fromFile(const std::filesystem::path& file, std::string_view magic,
                                std::uint32_t version, std::vector<std::string> names,
                                bool checksums = true);
  // the next section's payload; `name` must be the next of `names`
  ByteReader next(std::string_view name);
  // any section's payload, out of order (what a look at one field needs)
  ByteReader section(std::string_view name) const;

 private:
  SectionReader(std::unique_ptr<ByteSource> source, std::string_view magic, std::uint32_t version,
                std::vector<std::string> names, bool checksums);
  void check(std::string_view magic, std::uint32_t version, bool checksums);
  std::unique_ptr<ByteSource> source_;  // the readers point to it: it stays where it is
  std::vector<std::string> names_;
  std::vector<std::uint64_t> offsets_, lengths_;  // each payload in the source
  std::size_t next_ = 0;
};

}  // namespace demcrete
