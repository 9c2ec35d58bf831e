#include "record/binary_sections.hpp"

#include <bit>
#include <cstring>

#include <fmt/format.h>

#include "core/hash.hpp"

namespace demcrete {

static_assert(std::endian::native == std::endian::little, "sections are written little endian");

namespace {

constexpr std::size_t headerBytes = 8 + 4 + 4;
constexpr std::size_t maxNameLength = 64;

std::string sectionName(std::size_t k, std::string_view name) {
  return fmt::format("section {} \"{}\"", k + 1, name);
}

// little-endian values at a position of a byte string known to hold them
template <class T>
T at(std::string_view bytes, std::size_t offset) {
  T v;
  std::memcpy(&v, bytes.data() + offset, sizeof v);
  return v;
}

}  // namespace

void ByteWriter::put(const void* v, std::size_t n) {
  bytes_.append(static_cast<const char*>(v), n);
}

void ByteReader::get(void* v, std::size_t n) {
  if (bytes_.size() - at_ < n)
    fail(fmt::format("truncated: {} bytes wanted at byte {} of {}", n, at_, bytes_.size()));
  std::memcpy(v, bytes_.data() + at_, n);
  at_ += n;
}

std::uint8_t ByteReader::u8() {
  std::uint8_t v;
  get(&v, sizeof v);
  return v;
}
std::uint32_t ByteReader::u32() {
  std::uint32_t v;
  get(&v, sizeof v);
  return v;
}
std::uint64_t ByteReader::u64() {
  std::uint64_t v;
  get(&v, sizeof v);
  return v;
}
std::int64_t ByteReader::i64() {
  std::int64_t v;
  get(&v, sizeof v);
  return v;
}
double ByteReader::f64() {
  double v;
  get(&v, sizeof v);
  return v;
}

bool ByteReader::flag() {
  const std::uint8_t v = u8();
  if (v > 1) fail(fmt::format("a flag of value {} at byte {}; allowed: 0 or 1", v, at_ - 1));
  return v == 1;
}

std::string ByteReader::text() {
  const std::size_t n = count(1);
  std::string s(bytes_.substr(at_, n));
  at_ += n;
  return s;
}

std::uint8_t ByteReader::below(std::uint8_t limit, std::string_view what) {
  const std::uint8_t v = u8();
  if (v >= limit) fail(fmt::format("{} = {}; allowed: below {}", what, v, limit));
  return v;
}

std::size_t ByteReader::count(std::size_t itemBytes) {
  const std::uint64_t n = u64();
  const std::size_t left = bytes_.size() - at_;
  if (n > left / std::max<std::size_t>(itemBytes, 1))
    fail(fmt::format("a count of {} at byte {}: more than the {} bytes left can hold", n, at_ - 8,
                     left));
  return std::size_t(n);
}

void ByteReader::finish() const {
  if (at_ != bytes_.size())
    fail(fmt::format("{} bytes more than its fields ({} of {} read)", bytes_.size() - at_, at_,
                     bytes_.size()));
}

void ByteReader::fail(const std::string& what) const {
  throw FormatError(fmt::format("{}: {}", where_, what));
}

ByteWriter& SectionWriter::add(std::string name) {
  sections_.emplace_back(std::move(name), ByteWriter{});
  return sections_.back().second;
}

std::string SectionWriter::file(std::string_view magic, std::uint32_t version) const {
  ByteWriter out;
  std::string head(magic.substr(0, 8));
  head.resize(8, '\0');
  ByteWriter header;
  for (char c : head) header.u8(std::uint8_t(c));
  header.u32(version);
  header.u32(std::uint32_t(sections_.size()));
  std::string file = header.bytes();
  ByteWriter crc;
  crc.u32(crc32(file));
  file += crc.bytes();
  for (const auto& [name, payload] : sections_) {
    ByteWriter s;
    s.u8(std::uint8_t(name.size()));
    std::string bytes = s.bytes() + name;
    ByteWriter length;
    length.u64(payload.bytes().size());
    bytes += length.bytes();
    bytes += payload.bytes();
    ByteWriter sum;
    sum.u32(crc32(bytes));
    file += bytes;
    file += sum.bytes();
  }
  return file;
}

SectionReader::SectionReader(std::string_view file, std::string_view magic, std::uint32_t version,
                             std::vector<std::string> names, bool checksums)
    : names_(std::move(names)) {
  // the header: what the file is, its version and how many sections it has
  auto header = [](const std::string& what) { throw FormatError("header: " + what); };
  if (file.size() < headerBytes + 4)
    header(fmt::format("truncated: {} bytes; a checkpoint starts with {}", file.size(),
                       headerBytes + 4));
  std::string expected(magic.substr(0, 8));
  expected.resize(8, '\0');
  if (file.substr(0, 8) != expected) header("not a demcrete checkpoint (wrong magic word)");
  if (checksums && at<std::uint32_t>(file, headerBytes) != crc32(file.substr(0, headerBytes)))
    header("checksum mismatch (damaged)");
  const auto fileVersion = at<std::uint32_t>(file, 8);
  if (fileVersion != version)
    header(fmt::format("format version {}; this demcrete reads version {}", fileVersion, version));
  const auto count = at<std::uint32_t>(file, 12);
  if (count != names_.size())
    header(fmt::format("{} sections; this format has {}", count, names_.size()));

  // each section: its name, its length within the file, its checksum
  std::size_t offset = headerBytes + 4;
  for (std::size_t k = 0; k < names_.size(); ++k) {
    const std::string where = sectionName(k, names_[k]);
    auto fail = [&](const std::string& what) { throw FormatError(where + ": " + what); };
    const std::size_t start = offset, left = file.size() - offset;
    if (left == 0) fail("missing: the file ends before it (truncated)");
    const std::size_t nameLength = std::uint8_t(file[offset]);
    if (nameLength > maxNameLength || left < 1 + nameLength + 8)
      fail(fmt::format("truncated or damaged: {} bytes left for its name and length", left));
    const std::string_view name = file.substr(offset + 1, nameLength);
    const auto length = at<std::uint64_t>(file, offset + 1 + nameLength);
    offset += 1 + nameLength + 8;
    if (length > file.size() - offset || file.size() - offset - length < 4)
      fail(fmt::format("truncated: {} bytes of payload and checksum, {} left in the file",
                       length + 4, file.size() - offset));
    const std::string_view payload = file.substr(offset, std::size_t(length));
    offset += std::size_t(length);
    if (checksums && at<std::uint32_t>(file, offset) != crc32(file.substr(start, offset - start)))
      fail("checksum mismatch (damaged)");
    offset += 4;
    if (name != names_[k])
      fail(fmt::format("the file has \"{}\" here",
                       std::string(name.substr(0, std::min<std::size_t>(name.size(), 32)))));
    payloads_.push_back(payload);
  }
  if (offset != file.size())
    throw FormatError(fmt::format("after {}: {} bytes more than its sections",
                                  sectionName(names_.size() - 1, names_.back()),
                                  file.size() - offset));
}

ByteReader SectionReader::section(std::string_view name) const {
  for (std::size_t k = 0; k < names_.size(); ++k)
    if (names_[k] == name) return ByteReader(payloads_[k], sectionName(k, names_[k]));
  throw std::logic_error(fmt::format("SectionReader: no section \"{}\"", name));
}

ByteReader SectionReader::next(std::string_view name) {
  if (next_ >= names_.size() || names_[next_] != name)
    throw std::logic_error(fmt::format("SectionReader: section \"{}\" read out of order", name));
  const std::string where = sectionName(next_, names_[next_]);
  return ByteReader(payloads_[next_++], where);
}

}  // namespace demcrete
