#include "record/binary_sections.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cstring>
#include <system_error>

#include <fmt/format.h>

#include "core/hash.hpp"

namespace demcrete {

static_assert(std::endian::native == std::endian::little, "sections are written little endian");

namespace {

constexpr std::size_t headerBytes = 8 + 4 + 4;
constexpr std::size_t maxNameLength = 64;
// what a file reader takes at a time, and a checksum pass reads at a time
constexpr std::size_t fileWindow = std::size_t(1) << 16;
constexpr std::size_t checksumWindow = std::size_t(1) << 20;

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

template <class T>
std::string_view bytesOf(const T& v) {
  return {reinterpret_cast<const char*>(&v), sizeof v};
}

// the file's layout written as the sections come, each payload's length known beforehand;
// the section count, names and lengths must be the layout's
class FramedSections final : public SectionSink {
 public:
  FramedSections(ByteSink& out, std::string_view magic, std::uint32_t version,
                 const SectionLayout& layout)
      : out_(out), layout_(layout) {
    std::string head(magic.substr(0, 8));
    head.resize(8, '\0');
    head.append(bytesOf(version));
    head.append(bytesOf(std::uint32_t(layout.names.size())));
    head.append(bytesOf(crc32(head)));
    emit(head);
  }
  void begin(std::string_view name) override {
    if (k_ >= layout_.names.size() || layout_.names[k_] != name || name.size() > maxNameLength)
      differs(fmt::format("section \"{}\"", name));
    crc_ = 0;
    written_ = 0;
    std::string head(1, char(std::uint8_t(name.size())));
    head.append(name);
    head.append(bytesOf(layout_.lengths[k_]));
    crc_ = crc32(head);
    emit(head);
  }
  void payload(std::string_view bytes) override {
    crc_ = crc32(bytes, crc_);
    written_ += bytes.size();
    emit(bytes);
  }
  void end() override {
    if (written_ != layout_.lengths[k_])
      differs(fmt::format("{} bytes in {}, measured {}", written_,
                          sectionName(k_, layout_.names[k_]), layout_.lengths[k_]));
    emit(bytesOf(crc_));
    ++k_;
  }
  void finish() {
    if (k_ != layout_.names.size())
      differs(fmt::format("{} sections, measured {}", k_, layout_.names.size()));
    if (total_ != layout_.fileBytes)
      differs(fmt::format("{} bytes in the file, measured {}", total_, layout_.fileBytes));
  }

 private:
  void emit(std::string_view bytes) {
    total_ += bytes.size();
    out_.write(bytes);
  }
  [[noreturn]] static void differs(const std::string& what) {
    throw std::logic_error("sections written other than measured: " + what);
  }
  ByteSink& out_;
  const SectionLayout& layout_;
  std::size_t k_ = 0;
  std::uint32_t crc_ = 0;
  std::uint64_t written_ = 0, total_ = 0;
};

// the lengths of the sections as they come
class MeasuredSections final : public SectionSink {
 public:
  void begin(std::string_view name) override {
    layout.names.emplace_back(name);
    layout.lengths.push_back(0);
  }
  void payload(std::string_view bytes) override { layout.lengths.back() += bytes.size(); }
  void end() override {
    layout.fileBytes += 1 + layout.names.back().size() + 8 + layout.lengths.back() + 4;
  }
  SectionLayout layout{{}, {}, headerBytes + 4};
};

class MemorySource final : public ByteSource {
 public:
  explicit MemorySource(std::string_view bytes) : bytes_(bytes) {}
  std::uint64_t size() const override { return bytes_.size(); }
  std::string_view read(std::uint64_t offset, std::size_t n, std::string&) const override {
    return bytes_.substr(std::size_t(offset), n);
  }
  std::size_t window() const override { return bytes_.size(); }

 private:
  std::string_view bytes_;
};

std::string reason() { return std::error_code(errno, std::generic_category()).message(); }

// a file read with pread where needed: std::runtime_error naming it when it cannot be
class FileSource final : public ByteSource {
 public:
  explicit FileSource(const std::filesystem::path& file) : file_(file) {
    fd_ = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) fail("cannot open");
    struct stat st {};
    if (::fstat(fd_, &st) != 0) {
      const std::string why = reason();
      ::close(fd_);
      throw std::runtime_error(fmt::format("{}: cannot read its size: {}", file.string(), why));
    }
    size_ = std::uint64_t(st.st_size);
  }
  ~FileSource() override { ::close(fd_); }
  FileSource(const FileSource&) = delete;
  FileSource& operator=(const FileSource&) = delete;

  std::uint64_t size() const override { return size_; }
  std::string_view read(std::uint64_t offset, std::size_t n, std::string& scratch) const override {
    scratch.resize(n);
    std::size_t done = 0;
    while (done < n) {
      const ssize_t got = ::pread(fd_, scratch.data() + done, n - done, off_t(offset + done));
      if (got < 0 && errno == EINTR) continue;
      if (got < 0) fail("read failed");
      if (got == 0)
        throw std::runtime_error(
            fmt::format("{}: shorter than when it was opened", file_.string()));
      done += std::size_t(got);
    }
    return scratch;
  }
  std::size_t window() const override { return fileWindow; }

 private:
  [[noreturn]] void fail(const char* what) const {
    throw std::runtime_error(fmt::format("{}: {}: {}", file_.string(), what, reason()));
  }
  std::filesystem::path file_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

}  // namespace

void ByteWriter::put(const void* v, std::size_t n) {
  if (closed_) throw std::logic_error("ByteWriter: a value written after its section ended");
  bytes_.append(static_cast<const char*>(v), n);
  if (sink_ && bytes_.size() >= flushBytes) {
    sink_->payload(bytes_);
    bytes_.clear();
  }
}

void ByteWriter::close() {
  if (!sink_ || closed_) return;
  if (!bytes_.empty()) sink_->payload(bytes_);
  bytes_.clear();
  bytes_.shrink_to_fit();
  closed_ = true;
  sink_->end();
}

ByteWriter& SectionWriter::add(std::string name) {
  if (sink_) {
    if (!sections_.empty()) sections_.back().second.close();
    sink_->begin(name);
  }
  sections_.emplace_back(std::move(name), ByteWriter{sink_});
  return sections_.back().second;
}

void SectionWriter::finish() {
  if (sink_ && !sections_.empty()) sections_.back().second.close();
}

std::string SectionWriter::file(std::string_view magic, std::uint32_t version) const {
  if (sink_) throw std::logic_error("SectionWriter::file: the sections went to a sink");
  SectionLayout layout{{}, {}, headerBytes + 4};
  for (const auto& [name, payload] : sections_) {
    layout.names.push_back(name);
    layout.lengths.push_back(payload.bytes().size());
    layout.fileBytes += 1 + name.size() + 8 + payload.bytes().size() + 4;
  }
  StringSink out;
  FramedSections framed(out, magic, version, layout);
  for (const auto& [name, payload] : sections_) {
    framed.begin(name);
    framed.payload(payload.bytes());
    framed.end();
  }
  framed.finish();
  return std::move(out.bytes());
}

SectionLayout measureSections(const WriteSections& write) {
  MeasuredSections measured;
  SectionWriter w(measured);
  write(w);
  w.finish();
  return std::move(measured.layout);
}

void writeSectionFile(ByteSink& out, std::string_view magic, std::uint32_t version,
                      const SectionLayout& layout, const WriteSections& write) {
  FramedSections framed(out, magic, version, layout);
  SectionWriter w(framed);
  write(w);
  w.finish();
  framed.finish();
}

ByteReader::ByteReader(std::string_view bytes, std::string where)
    : length_(bytes.size()), taken_(bytes.size()), window_(bytes), where_(std::move(where)) {}

ByteReader::ByteReader(const ByteSource& source, std::uint64_t offset, std::uint64_t length,
                       std::string where)
    : source_(&source), offset_(offset), length_(length), where_(std::move(where)) {}

void ByteReader::refill() {
  const std::size_t n = std::size_t(std::min<std::uint64_t>(source_->window(), length_ - taken_));
  const std::string_view got = source_->read(offset_ + taken_, n, buffer_);
  inBuffer_ = got.data() == buffer_.data();
  window_ = inBuffer_ ? std::string_view() : got;
  taken_ += n;
  at_ = 0;
}

void ByteReader::get(void* v, std::size_t n) {
  if (left() < n)
    fail(fmt::format("truncated: {} bytes wanted at byte {} of {}", n, position(), length_));
  auto* out = static_cast<char*>(v);
  while (n > 0) {
    if (at_ == window().size()) refill();
    const std::size_t k = std::min(n, window().size() - at_);
    std::memcpy(out, window().data() + at_, k);
    at_ += k;
    out += k;
    n -= k;
  }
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
  if (v > 1) fail(fmt::format("a flag of value {} at byte {}; allowed: 0 or 1", v, position() - 1));
  return v == 1;
}

std::string ByteReader::text() {
  const std::size_t n = count(1);
  std::string s(n, '\0');
  get(s.data(), n);
  return s;
}

std::uint8_t ByteReader::below(std::uint8_t limit, std::string_view what) {
  const std::uint8_t v = u8();
  if (v >= limit) fail(fmt::format("{} = {}; allowed: below {}", what, v, limit));
  return v;
}

std::size_t ByteReader::count(std::size_t itemBytes) {
  const std::uint64_t n = u64();
  const std::uint64_t bytesLeft = left();
  if (n > bytesLeft / std::max<std::size_t>(itemBytes, 1))
    fail(fmt::format("a count of {} at byte {}: more than the {} bytes left can hold", n,
                     position() - 8, bytesLeft));
  return std::size_t(n);
}

void ByteReader::finish() const {
  if (left() != 0)
    fail(fmt::format("{} bytes more than its fields ({} of {} read)", left(), position(), length_));
}

void ByteReader::fail(const std::string& what) const {
  throw FormatError(fmt::format("{}: {}", where_, what));
}

SectionReader::SectionReader(std::string_view file, std::string_view magic, std::uint32_t version,
                             std::vector<std::string> names, bool checksums)
    : SectionReader(std::make_unique<MemorySource>(file), magic, version, std::move(names),
                    checksums) {}

SectionReader SectionReader::fromFile(const std::filesystem::path& file, std::string_view magic,
                                      std::uint32_t version, std::vector<std::string> names,
                                      bool checksums) {
  return SectionReader(std::make_unique<FileSource>(file), magic, version, std::move(names),
                       checksums);
}

SectionReader::SectionReader(std::unique_ptr<ByteSource> source, std::string_view magic,
                             std::uint32_t version, std::vector<std::string> names, bool checksums)
    : source_(std::move(source)), names_(std::move(names)) {
  check(magic, version, checksums);
}

void SectionReader::check(std::string_view magic, std::uint32_t version, bool checksums) {
  const ByteSource& file = *source_;
  const std::uint64_t size = file.size();
  std::string scratch;
  // the header: what the file is, its version and how many sections it has
  auto header = [](const std::string& what) { throw FormatError("header: " + what); };
  if (size < headerBytes + 4)
    header(fmt::format("truncated: {} bytes; a checkpoint starts with {}", size, headerBytes + 4));
  const std::string head(file.read(0, headerBytes + 4, scratch));
  std::string expected(magic.substr(0, 8));
  expected.resize(8, '\0');
  if (head.substr(0, 8) != expected) header("not a demcrete checkpoint (wrong magic word)");
  if (checksums &&
      at<std::uint32_t>(head, headerBytes) != crc32(std::string_view(head).substr(0, headerBytes)))
    header("checksum mismatch (damaged)");
  const auto fileVersion = at<std::uint32_t>(head, 8);
  if (fileVersion != version)
    header(fmt::format("format version {}; this demcrete reads version {}", fileVersion, version));
  const auto count = at<std::uint32_t>(head, 12);
  if (count != names_.size())
    header(fmt::format("{} sections; this format has {}", count, names_.size()));

  // each section: its name, its length within the file, its checksum
  std::uint64_t offset = headerBytes + 4;
  for (std::size_t k = 0; k < names_.size(); ++k) {
    const std::string where = sectionName(k, names_[k]);
    auto fail = [&](const std::string& what) { throw FormatError(where + ": " + what); };
    const std::uint64_t start = offset, left = size - offset;
    if (left == 0) fail("missing: the file ends before it (truncated)");
    const std::size_t nameLength = std::uint8_t(file.read(offset, 1, scratch)[0]);
    if (nameLength > maxNameLength || left < 1 + nameLength + 8)
      fail(fmt::format("truncated or damaged: {} bytes left for its name and length", left));
    const std::string frame(file.read(offset, 1 + nameLength + 8, scratch));
    const std::string_view name = std::string_view(frame).substr(1, nameLength);
    const auto length = at<std::uint64_t>(frame, 1 + nameLength);
    offset += 1 + nameLength + 8;
    if (length > size - offset || size - offset - length < 4)
      fail(fmt::format("truncated: {} bytes of payload and checksum, {} left in the file",
                       length + 4, size - offset));
    const std::uint64_t payload = offset;
    offset += length;
    if (checksums) {
      std::uint32_t crc = 0;
      for (std::uint64_t from = start; from < offset; from += checksumWindow)
        crc = crc32(
            file.read(from, std::size_t(std::min<std::uint64_t>(checksumWindow, offset - from)),
                      scratch),
            crc);
      if (at<std::uint32_t>(file.read(offset, 4, scratch), 0) != crc)
        fail("checksum mismatch (damaged)");
    }
    offset += 4;
    if (name != names_[k])
      fail(fmt::format("the file has \"{}\" here",
                       std::string(name.substr(0, std::min<std::size_t>(name.size(), 32)))));
    offsets_.push_back(payload);
    lengths_.push_back(length);
  }
  if (offset != size)
    throw FormatError(fmt::format("after {}: {} bytes more than its sections",
                                  sectionName(names_.size() - 1, names_.back()), size - offset));
}

ByteReader SectionReader::section(std::string_view name) const {
  for (std::size_t k = 0; k < names_.size(); ++k)
    if (names_[k] == name)
      return ByteReader(*source_, offsets_[k], lengths_[k], sectionName(k, names_[k]));
  throw std::logic_error(fmt::format("SectionReader: no section \"{}\"", name));
}

ByteReader SectionReader::next(std::string_view name) {
  if (next_ >= names_.size() || names_[next_] != name)
    throw std::logic_error(fmt::format("SectionReader: section \"{}\" read out of order", name));
  const std::size_t k = next_++;
  return ByteReader(*source_, offsets_[k], lengths_[k], sectionName(k, names_[k]));
}

}  // namespace demcrete
