#include "setup/stl_file.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <tuple>

#include <fmt/format.h>

#include "detect/mesh_topology.hpp"
#include "setup/config_reader.hpp"

namespace demcrete {

namespace {

// the binary layout: header, triangle count, then per triangle a normal, three corners
// (12 single-precision numbers) and a 2-byte attribute
constexpr std::size_t headerBytes = 80;
constexpr std::size_t countBytes = 4;
constexpr std::size_t facetBytes = 50;
constexpr std::size_t facetNumbers = 12;
// the longest piece of a bad token quoted in a message
constexpr std::size_t quotedLength = 24;

class StlReader {
 public:
  StlReader(std::string key, std::string path, double scale)
      : key_(std::move(key)), path_(std::move(path)), scale_(scale) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw ConfigError(fmt::format("{} = \"{}\": {}", key_, path_, what));
  }

  // the corners of every triangle, scaled, three per triangle, in file order
  std::vector<Vec3> corners(const std::string& bytes) {
    if (isBinary(bytes)) return binaryCorners(bytes);
    text_ = bytes;
    return asciiCorners();
  }

 private:
  static std::uint32_t littleEndian32(const std::string& bytes, std::size_t at) {
    std::uint32_t v = 0;
    for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(bytes[at + k]);
    return v;
  }

  static bool isBinary(const std::string& bytes) {
    if (bytes.size() < headerBytes + countBytes) return false;
    const std::uint64_t count = littleEndian32(bytes, headerBytes);
    return bytes.size() == headerBytes + countBytes + facetBytes * count;
  }

  Vec3 scaled(double x, double y, double z, std::size_t facet) const {
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      fail(fmt::format("triangle {} has a coordinate that is not a finite number", facet + 1));
    return Vec3{x, y, z} * scale_;
  }

  std::vector<Vec3> binaryCorners(const std::string& bytes) const {
    const std::size_t count = littleEndian32(bytes, headerBytes);
    std::vector<Vec3> corners;
    corners.reserve(3 * count);
    for (std::size_t f = 0; f < count; ++f) {
      const std::size_t at = headerBytes + countBytes + facetBytes * f;
      float v[facetNumbers];
      for (std::size_t k = 0; k < facetNumbers; ++k)
        v[k] = std::bit_cast<float>(littleEndian32(bytes, at + 4 * k));
      // numbers 0-2 are the stored normal, ignored
      for (int c = 1; c <= 3; ++c)
        corners.push_back(scaled(v[3 * c], v[3 * c + 1], v[3 * c + 2], f));
    }
    return corners;
  }

  // the next whitespace-separated word, "" at the end
  std::string_view word() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) {
      if (text_[at_] == '\n') ++line_;
      ++at_;
    }
    const std::size_t begin = at_;
    while (at_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
    return std::string_view(text_).substr(begin, at_ - begin);
  }

  void skipLine() {
    while (at_ < text_.size() && text_[at_] != '\n') ++at_;
  }

  // a word for a message: printable, short
  static std::string quoted(std::string_view w) {
    if (w.empty()) return "the end of the file";
    std::string q(w.substr(0, quotedLength));
    for (char& ch : q)
      if (!std::isprint(static_cast<unsigned char>(ch))) ch = '?';
    return fmt::format("'{}'{}", q, w.size() > quotedLength ? "..." : "");
  }

  static bool sameWord(std::string_view w, std::string_view keyword) {
    return w.size() == keyword.size() &&
           std::equal(w.begin(), w.end(), keyword.begin(), [](char a, char b) {
             return std::tolower(static_cast<unsigned char>(a)) == b;
           });
  }

  void expect(std::string_view keyword) {
    const std::string_view w = word();
    if (!sameWord(w, keyword))
      fail(
          fmt::format("line {}: expected '{}', found {}; allowed: ASCII STL (solid, facet "
                      "normal, outer loop, vertex x3, endloop, endfacet, endsolid) or binary STL",
                      line_, keyword, quoted(w)));
  }

  double number() {
    std::string_view w = word();
    std::string_view digits = !w.empty() && w.front() == '+' ? w.substr(1) : w;
    double v = 0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    if (w.empty() || error != std::errc() || end != digits.data() + digits.size() ||
        !std::isfinite(v))
      fail(fmt::format("line {}: expected a finite number, found {}", line_, quoted(w)));
    return v;
  }

  std::vector<Vec3> asciiCorners() {
    std::vector<Vec3> corners;
    std::string_view w = word();
    if (!sameWord(w, "solid"))
      fail(
          "neither binary STL (an 80-byte header and a triangle count that matches the "
          "file's size) nor ASCII STL (starting with 'solid')");
    // solids, each "solid NAME" ... "endsolid NAME"
    while (sameWord(w, "solid")) {
      skipLine();
      for (w = word(); sameWord(w, "facet"); w = word()) {
        expect("normal");
        for (int k = 0; k < 3; ++k) number();
        expect("outer");
        expect("loop");
        const std::size_t facet = corners.size() / 3;
        for (int c = 0; c < 3; ++c) {
          expect("vertex");
          const double x = number(), y = number(), z = number();
          corners.push_back(scaled(x, y, z, facet));
        }
        expect("endloop");
        expect("endfacet");
      }
      if (!sameWord(w, "endsolid"))
        fail(fmt::format("line {}: expected 'facet' or 'endsolid', found {}", line_, quoted(w)));
      skipLine();
      w = word();
    }
    if (!w.empty())
      fail(fmt::format("line {}: expected 'solid' or the end of the file, found {}", line_,
                       quoted(w)));
    return corners;
  }

  std::string key_, path_;
  double scale_;
  std::string text_;
  std::size_t at_ = 0;
  int line_ = 1;
};

// the corners welded into vertices (equal coordinates, -0 as +0), numbered in order of first
// appearance
TriangleMesh weld(const std::vector<Vec3>& corners) {
  using Bits = std::tuple<std::uint64_t, std::uint64_t, std::uint64_t>;
  auto bits = [](const Vec3& v) {
    // adding +0 turns -0 into +0 and leaves every other value as it is
    return Bits{std::bit_cast<std::uint64_t>(v.x + 0.0), std::bit_cast<std::uint64_t>(v.y + 0.0),
                std::bit_cast<std::uint64_t>(v.z + 0.0)};
  };
  std::vector<std::pair<Bits, Index>> order(corners.size());
  for (std::size_t i = 0; i < corners.size(); ++i) order[i] = {bits(corners[i]), Index(i)};
  std::sort(order.begin(), order.end());
  // each corner's first equal corner
  std::vector<Index> first(corners.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    first[order[k].second] = k > 0 && order[k].first == order[k - 1].first
                                 ? first[order[k - 1].second]
                                 : order[k].second;

  TriangleMesh mesh;
  std::vector<Index> vertexOf(corners.size());
  mesh.triangle.resize(corners.size() / 3);
  for (std::size_t i = 0; i < corners.size(); ++i) {
    if (first[i] == i) {
      vertexOf[i] = Index(mesh.vertex.size());
      mesh.vertex.push_back(corners[i] + Vec3{});  // + 0: -0 stored as +0
    }
    mesh.triangle[i / 3][i % 3] = vertexOf[first[i]];
  }
  return mesh;
}

std::string point(const Vec3& v) { return fmt::format("({}, {}, {})", v.x, v.y, v.z); }

}  // namespace

TriangleMesh readStl(const std::string& path, const std::string& key, double scale) {
  StlReader reader(key, path, scale);
  if (!(scale > 0) || !std::isfinite(scale))
    reader.fail(
        fmt::format("the length scale {} is not allowed; allowed: a finite number > 0", scale));
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    reader.fail("is a folder; allowed: a readable STL file");
  std::ifstream in(path, std::ios::binary);
  if (!in) reader.fail("cannot open the file; allowed: a readable STL file");
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) reader.fail("cannot read the file");
  const std::vector<Vec3> corners = reader.corners(content.str());
  if (corners.empty()) reader.fail("no triangles; allowed: a mesh of at least one triangle");

  TriangleMesh mesh = weld(corners);
  // degenerate triangles, against the size of the whole mesh
  Vec3 lo = mesh.vertex[0], hi = mesh.vertex[0];
  for (const Vec3& v : mesh.vertex) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  const double size2 = squaredNorm(hi - lo);
  for (std::size_t t = 0; t < mesh.triangle.size(); ++t) {
    const auto& [i, j, k] = mesh.triangle[t];
    const Vec3 &a = mesh.vertex[i], &b = mesh.vertex[j], &c = mesh.vertex[k];
    if (!(norm(cross(b - a, c - a)) > degenerateAreaTolerance * size2))
      reader.fail(fmt::format(
          "triangle {} (counting from 1) is degenerate, corners {} {} {}: twice its area is at "
          "most {} x the squared bounding-box diagonal ({} m^2); allowed: triangles with three "
          "corners not on one line",
          t + 1, point(a), point(b), point(c), degenerateAreaTolerance, size2));
  }
  return mesh;
}

void writeStl(const std::string& path, const TriangleMesh& mesh, StlFormat format,
              const std::string& name) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(fmt::format("{}: cannot write", path));
  auto normal = [&](const std::array<Index, 3>& t) {
    const Vec3 n =
        cross(mesh.vertex[t[1]] - mesh.vertex[t[0]], mesh.vertex[t[2]] - mesh.vertex[t[0]]);
    const double length = norm(n);
    return length > 0 ? n * (1.0 / length) : n;
  };
  if (format == StlFormat::ascii) {
    out << "solid " << name << '\n';
    for (const auto& t : mesh.triangle) {
      const Vec3 n = normal(t);
      out << fmt::format("  facet normal {} {} {}\n    outer loop\n", n.x, n.y, n.z);
      for (Index v : t)
        out << fmt::format("      vertex {} {} {}\n", mesh.vertex[v].x, mesh.vertex[v].y,
                           mesh.vertex[v].z);
      out << "    endloop\n  endfacet\n";
    }
    out << "endsolid " << name << '\n';
  } else {
    std::string bytes(headerBytes, '\0');
    std::memcpy(bytes.data(), name.data(), std::min(name.size(), headerBytes));
    auto put32 = [&](std::uint32_t v) {
      for (int k = 0; k < 4; ++k) bytes.push_back(static_cast<char>((v >> (8 * k)) & 0xffu));
    };
    auto putVec = [&](const Vec3& v) {
      for (double x : {v.x, v.y, v.z}) put32(std::bit_cast<std::uint32_t>(static_cast<float>(x)));
    };
    put32(static_cast<std::uint32_t>(mesh.triangle.size()));
    for (const auto& t : mesh.triangle) {
      putVec(normal(t));
      for (Index v : t) putVec(mesh.vertex[v]);
      bytes.append(2, '\0');  // the attribute
    }
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  if (!out.flush()) throw std::runtime_error(fmt::format("{}: cannot write", path));
}

void requireClosed(const TriangleMesh& mesh, const std::string& key, const std::string& path) {
  const MeshTopology topology = meshTopology(mesh);
  const std::optional<Index> open = firstOpenEdge(mesh, topology);
  if (mesh.triangle.empty())
    throw ConfigError(
        fmt::format("{} = \"{}\": no triangles; allowed: a closed surface", key, path));
  if (!open) return;
  const auto [a, b] = topology.edge[*open];
  const Index on =
      topology.edgeTriangles.offsets[*open + 1] - topology.edgeTriangles.offsets[*open];
  throw ConfigError(fmt::format(
      "{} = \"{}\": not a closed surface: the edge from {} to {} lies on {} triangle(s){}; "
      "allowed: every edge on exactly two triangles that run along it in opposite directions",
      key, path, point(mesh.vertex[a]), point(mesh.vertex[b]), on,
      on == 2 ? " running along it in the same direction" : ""));
}

}  // namespace demcrete
