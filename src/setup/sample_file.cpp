#include "setup/sample_file.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "record/atomic_file.hpp"

namespace demcrete {
namespace {

constexpr std::string_view magic = "demcrete-sample";
constexpr std::string_view endMarker = "end";
constexpr int yadeColumns = 5;           // x y z r clumpId
constexpr long yadeUnclumped = -1;       // YADE's clumpId of a sphere in no clump
constexpr std::size_t quoteLength = 60;  // longest piece of a bad line quoted in a message
constexpr std::size_t minRowBytes = 8;   // the shortest sphere row: "0 0 0 1\n"
constexpr std::string_view axisNames[] = {"x", "y", "z"};
constexpr double fitTolerance = 1e-12;  // relative: a cylinder fits its box to rounding

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

template <typename T>
std::optional<T> number(std::string_view word) {
  if (!word.empty() && word.front() == '+') word.remove_prefix(1);
  T value{};
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (error != std::errc() || end != word.data() + word.size()) return std::nullopt;
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value)) return std::nullopt;
  }
  return value;
}

std::string shown(std::string_view line) {
  return fmt::format("'{}{}'", line.substr(0, quoteLength), line.size() > quoteLength ? "..." : "");
}

// a sphere row: x y z r with finite numbers and r > 0
std::optional<std::pair<Vec3, double>> sphereRow(const std::vector<std::string_view>& w) {
  if (w.size() < 4) return std::nullopt;
  const auto x = number<double>(w[0]), y = number<double>(w[1]), z = number<double>(w[2]),
             r = number<double>(w[3]);
  if (!x || !y || !z || !r || !(*r > 0)) return std::nullopt;
  return std::pair{Vec3{*x, *y, *z}, *r};
}

// the lines of a text file, without line ends
class LineReader {
 public:
  explicit LineReader(const std::filesystem::path& file) : file_(file), in_(file) {
    if (!in_) throw SampleFileError(fmt::format("{}: cannot open", file_.string()));
  }
  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    ++number_;
    return true;
  }
  // the last line read had no line end: the file was cut in the middle of it
  bool cutOff() const { return in_.eof(); }
  [[noreturn]] void fail(const std::string& what) const {
    throw SampleFileError(fmt::format("{}: {}", file_.string(), what));
  }
  [[noreturn]] void failHere(const std::string& what) const {
    fail(fmt::format("line {}: {}", number_, what));
  }

 private:
  std::filesystem::path file_;
  std::ifstream in_;
  long number_ = 0;
};

// the next header line "<key> values...", with its values
std::vector<std::string_view> header(LineReader& in, std::string& line, std::string_view key,
                                     std::size_t values, std::string_view expected) {
  if (!in.next(line)) in.fail(fmt::format("truncated: the file ends before the '{}' line", key));
  std::vector<std::string_view> w = words(line);
  if (w.size() != values + 1 || w[0] != key)
    in.failHere(fmt::format("expected '{} {}', got {}", key, expected, shown(line)));
  w.erase(w.begin());
  return w;
}

// the shape line of version 2: "shape box", or "shape cylinder|disc AXIS DIAMETER LENGTH",
// the cylinder inside its bounding box
SampleShape shapeLine(LineReader& in, std::string& line, const Box& box) {
  if (!in.next(line)) in.fail("truncated: the file ends before the 'shape' line");
  const std::vector<std::string_view> w = words(line);
  const std::string expected =
      "expected 'shape box' or 'shape cylinder|disc AXIS DIAMETER LENGTH' (AXIS x, y or z)";
  if (w.empty() || w[0] != "shape") in.failHere(fmt::format("{}, got {}", expected, shown(line)));
  SampleShape shape;
  if (w.size() == 2 && w[1] == "box") return shape;
  if (w.size() != 5 || (w[1] != "cylinder" && w[1] != "disc"))
    in.failHere(fmt::format("{}, got {}", expected, shown(line)));
  shape.kind = w[1] == "cylinder" ? ShapeKind::cylinder : ShapeKind::disc;
  const auto axis = std::find(std::begin(axisNames), std::end(axisNames), w[2]);
  if (axis == std::end(axisNames))
    in.failHere(fmt::format("shape axis {}; allowed: x, y or z", w[2]));
  shape.axis = int(axis - std::begin(axisNames));
  const auto diameter = number<double>(w[3]), length = number<double>(w[4]);
  if (!diameter || !length || !(*diameter > 0) || !(*length > 0))
    in.failHere(
        fmt::format("shape diameter {} and length {}: allowed: finite numbers > 0", w[3], w[4]));
  shape.diameter = *diameter;
  shape.length = *length;
  const Vec3 size = box.size();
  const int a = (shape.axis + 1) % 3, b = (shape.axis + 2) % 3;
  const double slack = 1 + fitTolerance;
  if (shape.length > component(size, shape.axis) * slack ||
      shape.diameter > std::min(component(size, a), component(size, b)) * slack)
    in.failHere(fmt::format("the {} ({} x {} m) does not fit its box", w[1], w[3], w[4]));
  return shape;
}

std::string row(const Vec3& p, double r) {
  return fmt::format("{:.17g} {:.17g} {:.17g} {:.17g}\n", p.x, p.y, p.z, r);
}

}  // namespace

void writeSample(const std::filesystem::path& file, const Sample& sample) {
  const SampleShape& shape = sample.shape;
  std::string text =
      fmt::format("{} {}\n", magic, shape.round() ? sampleFormatVersion : boxSampleFormatVersion);
  const Box& b = sample.box;
  text += fmt::format("box {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", b.lo.x, b.lo.y,
                      b.lo.z, b.hi.x, b.hi.y, b.hi.z);
  if (shape.round())
    text += fmt::format("shape {} {} {:.17g} {:.17g}\n", shapeName(shape.kind),
                        axisNames[shape.axis], shape.diameter, shape.length);
  text += fmt::format("seed {}\ncount {}\n", sample.seed, sample.size());
  for (std::size_t i = 0; i < sample.size(); ++i) text += row(sample.position[i], sample.radius[i]);
  text += fmt::format("{}\n", endMarker);
  writeFileAtomically(file, text);
}

Sample readSample(const std::filesystem::path& file) {
  LineReader in(file);
  std::string line;
  Sample sample;

  // the format and its version
  if (!in.next(line)) in.fail("empty file; expected a demcrete sample");
  std::vector<std::string_view> w = words(line);
  if (w.size() != 2 || w[0] != magic)
    in.fail(fmt::format("not a demcrete sample: line 1 is {}, expected '{} {}'", shown(line), magic,
                        sampleFormatVersion));
  const auto version = number<int>(w[1]);
  if (version != sampleFormatVersion && version != boxSampleFormatVersion)
    in.fail(fmt::format("sample format version {}; this demcrete reads versions {} and {}", w[1],
                        boxSampleFormatVersion, sampleFormatVersion));

  // box, seed, count
  w = header(in, line, "box", 6, "LO_X LO_Y LO_Z HI_X HI_Y HI_Z");
  double c[6];
  for (int k = 0; k < 6; ++k) {
    const auto v = number<double>(w[k]);
    if (!v) in.failHere(fmt::format("box value {} is not a finite number", w[k]));
    c[k] = *v;
  }
  sample.box = {{c[0], c[1], c[2]}, {c[3], c[4], c[5]}};
  if (!(c[0] < c[3] && c[1] < c[4] && c[2] < c[5]))
    in.failHere("the box's upper corner must be above its lower corner on every axis");
  if (version == sampleFormatVersion) sample.shape = shapeLine(in, line, sample.box);
  w = header(in, line, "seed", 1, "SEED");
  const auto seed = number<std::uint64_t>(w[0]);
  if (!seed) in.failHere(fmt::format("seed {} is not an integer >= 0", w[0]));
  sample.seed = *seed;
  w = header(in, line, "count", 1, "N");
  const auto count = number<std::size_t>(w[0]);
  if (!count) in.failHere(fmt::format("count {} is not an integer >= 0", w[0]));
  // checked against the file's size before anything is allocated
  std::error_code error;
  const std::uintmax_t bytes = std::filesystem::file_size(file, error);
  if (!error && *count > bytes / minRowBytes)
    in.failHere(fmt::format(
        "count {}: more spheres than the file's {} bytes can hold (truncated, or a wrong count)",
        *count, bytes));

  // the spheres, then the end marker
  sample.position.reserve(error ? 0 : *count);
  sample.radius.reserve(error ? 0 : *count);
  while (sample.size() < *count) {
    if (!in.next(line))
      in.fail(fmt::format("truncated: {} of the {} spheres of 'count', then the end of the file",
                          sample.size(), *count));
    w = words(line);
    if (w.size() == 1 && w[0] == endMarker)
      in.failHere(fmt::format("wrong count: 'count' says {} spheres, 'end' comes after {}", *count,
                              sample.size()));
    const auto sphere = w.size() == 4 ? sphereRow(w) : std::nullopt;
    if (!sphere && in.cutOff())
      in.failHere(fmt::format("truncated: the file ends inside sphere {} of {}: {}",
                              sample.size() + 1, *count, shown(line)));
    if (!sphere)
      in.failHere(fmt::format("expected a sphere 'X Y Z R' (4 finite numbers, R > 0), got {}",
                              shown(line)));
    sample.position.push_back(sphere->first);
    sample.radius.push_back(sphere->second);
  }
  if (!in.next(line))
    in.fail(fmt::format("truncated: no '{}' line after the {} spheres", endMarker, *count));
  w = words(line);
  if (w.size() != 1 || w[0] != endMarker) {
    if (sphereRow(w))
      in.failHere(fmt::format("wrong count: more sphere rows than the {} of 'count'", *count));
    in.failHere(fmt::format("expected '{}', got {}", endMarker, shown(line)));
  }
  while (in.next(line))
    if (!words(line).empty())
      in.failHere(fmt::format("text after '{}': {}", endMarker, shown(line)));
  return sample;
}

void exportSphereText(const std::filesystem::path& file, const Sample& sample) {
  std::string text;
  for (std::size_t i = 0; i < sample.size(); ++i) text += row(sample.position[i], sample.radius[i]);
  writeFileAtomically(file, text);
}

Sample importSphereText(const std::filesystem::path& file, const std::optional<Box>& box) {
  LineReader in(file);
  std::string line;
  Sample sample;
  while (in.next(line)) {
    const std::vector<std::string_view> w = words(line);
    if (w.empty() || w[0].front() == '#') continue;
    const auto sphere = w.size() == 4 || w.size() == yadeColumns ? sphereRow(w) : std::nullopt;
    if (!sphere)
      in.failHere(
          fmt::format("expected 'x y z r' or 'x y z r clumpId' (finite numbers, r > 0), "
                      "got {}",
                      shown(line)));
    if (w.size() == yadeColumns && number<long>(w[4]) != yadeUnclumped)
      in.failHere(
          fmt::format("clumpId {}: demcrete has no clumps; allowed: {}", w[4], yadeUnclumped));
    sample.position.push_back(sphere->first);
    sample.radius.push_back(sphere->second);
  }
  if (sample.size() == 0) in.fail("no spheres (expected lines 'x y z r')");

  if (box) {
    sample.box = *box;
  } else {
    constexpr double inf = std::numeric_limits<double>::infinity();
    Box b{{inf, inf, inf}, {-inf, -inf, -inf}};
    for (std::size_t i = 0; i < sample.size(); ++i) {
      const Vec3& p = sample.position[i];
      const double r = sample.radius[i];
      b.lo = {std::min(b.lo.x, p.x - r), std::min(b.lo.y, p.y - r), std::min(b.lo.z, p.z - r)};
      b.hi = {std::max(b.hi.x, p.x + r), std::max(b.hi.y, p.y + r), std::max(b.hi.z, p.z + r)};
    }
    sample.box = b;
  }
  sample.seed = 0;
  return sample;
}

}  // namespace demcrete
