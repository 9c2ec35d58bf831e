#include "record/vtk_polydata.hpp"

#include <bit>
#include <cstring>
#include <stdexcept>
#include <type_traits>

#include <fmt/format.h>

#include "record/atomic_file.hpp"

namespace demcrete {

static_assert(std::endian::native == std::endian::little, "VTK output is written little endian");

namespace {

constexpr std::size_t valueBufferBytes = std::size_t(1) << 16;

void put(VtkValueWriter& w, double v) { w.f64(v); }
void put(VtkValueWriter& w, std::int32_t v) { w.i32(v); }
void put(VtkValueWriter& w, std::int64_t v) { w.i64(v); }
void put(VtkValueWriter& w, const Vec3& v) { w.vec3(v); }

template <class T>
constexpr VtkType typeOf() {
  if constexpr (std::is_same_v<T, std::int32_t>) return VtkType::int32;
  if constexpr (std::is_same_v<T, std::int64_t>) return VtkType::int64;
  return VtkType::float64;
}

const char* typeName(VtkType t) {
  return t == VtkType::int32 ? "Int32" : (t == VtkType::int64 ? "Int64" : "Float64");
}

// the offsets of `count` cells of `corners` points each: corners, 2 corners, ...
VtkValues cellOffsets(std::size_t count, std::int64_t corners) {
  return [count, corners](VtkValueWriter& w) {
    for (std::size_t k = 0; k < count; ++k) w.i64(corners * std::int64_t(k + 1));
  };
}

class StreamSink final : public ByteSink {
 public:
  explicit StreamSink(std::ofstream& s) : s_(s) {}
  void write(std::string_view bytes) override {
    s_.write(bytes.data(), std::streamsize(bytes.size()));
  }

 private:
  std::ofstream& s_;
};

// the bytes of the ranks but rank 0, which writes the file
class NullSink final : public ByteSink {
 public:
  void write(std::string_view) override {}
};

}  // namespace

void VtkValueWriter::put(const void* v, std::size_t n) {
  buffer_.append(static_cast<const char*>(v), n);
  if (buffer_.size() >= valueBufferBytes) flush();
}

void VtkValueWriter::flush() {
  out_.write(buffer_);
  written_ += buffer_.size();
  buffer_.clear();
}

std::uint64_t VtkPolyData::Array::bytes() const {
  return count * std::uint64_t(components) * (type == VtkType::int32 ? 4 : 8);
}

template <class T>
VtkPolyData::Array VtkPolyData::kept(std::string name, std::vector<T> values) {
  auto held = std::make_shared<const std::vector<T>>(std::move(values));
  Array a{std::move(name), typeOf<T>(), std::is_same_v<T, Vec3> ? 3 : 1, held->size(), {}};
  a.values = [held](VtkValueWriter& w) {
    for (const T& v : *held) put(w, v);
  };
  return a;
}

VtkPolyData::VtkPolyData(std::vector<Vec3> points)
    : pointCount_(points.size()), points_(kept("Points", std::move(points))) {}

VtkPolyData::VtkPolyData(std::size_t count, VtkValues positions)
    : pointCount_(count), points_{"Points", VtkType::float64, 3, count, std::move(positions)} {}

void VtkPolyData::verticesForAllPoints() {
  cellKind_ = CellKind::vertices;
  const std::size_t n = pointCount_;
  connectivity_ = {"connectivity", VtkType::int64, 1, n, [n](VtkValueWriter& w) {
                     for (std::size_t i = 0; i < n; ++i) w.i64(std::int64_t(i));
                   }};
  offsets_ = {"offsets", VtkType::int64, 1, n, cellOffsets(n, 1)};
  cellCount_ = n;
}

void VtkPolyData::lines(std::vector<std::int64_t> from, std::vector<std::int64_t> to) {
  if (from.size() != to.size()) throw std::logic_error("VtkPolyData::lines: unequal ends");
  const std::size_t n = from.size();
  auto ends = std::make_shared<const std::array<std::vector<std::int64_t>, 2>>(
      std::array{std::move(from), std::move(to)});
  lines(n, [ends](VtkValueWriter& w) {
    for (std::size_t k = 0; k < (*ends)[0].size(); ++k) {
      w.i64((*ends)[0][k]);
      w.i64((*ends)[1][k]);
    }
  });
}

void VtkPolyData::lines(std::size_t count, VtkValues ends) {
  cellKind_ = CellKind::lines;
  connectivity_ = {"connectivity", VtkType::int64, 1, 2 * count, std::move(ends)};
  offsets_ = {"offsets", VtkType::int64, 1, count, cellOffsets(count, 2)};
  cellCount_ = count;
}

void VtkPolyData::triangles(const std::vector<std::array<std::int64_t, 3>>& corners) {
  cellKind_ = CellKind::polygons;
  std::vector<std::int64_t> flat;
  flat.reserve(3 * corners.size());
  for (const auto& c : corners) flat.insert(flat.end(), c.begin(), c.end());
  connectivity_ = kept("connectivity", std::move(flat));
  offsets_ = {"offsets", VtkType::int64, 1, corners.size(), cellOffsets(corners.size(), 3)};
  cellCount_ = corners.size();
}

void VtkPolyData::pointArray(std::string name, std::vector<double> values) {
  pointArrays_.push_back(kept(std::move(name), std::move(values)));
}
void VtkPolyData::pointArray(std::string name, std::vector<Vec3> values) {
  pointArrays_.push_back(kept(std::move(name), std::move(values)));
}
void VtkPolyData::pointArray(std::string name, std::vector<std::int32_t> values) {
  pointArrays_.push_back(kept(std::move(name), std::move(values)));
}
void VtkPolyData::cellArray(std::string name, std::vector<double> values) {
  cellArrays_.push_back(kept(std::move(name), std::move(values)));
}
void VtkPolyData::cellArray(std::string name, std::vector<Vec3> values) {
  cellArrays_.push_back(kept(std::move(name), std::move(values)));
}
void VtkPolyData::cellArray(std::string name, std::vector<std::int32_t> values) {
  cellArrays_.push_back(kept(std::move(name), std::move(values)));
}
void VtkPolyData::pointArray(std::string name, VtkType type, int components, VtkValues values) {
  pointArrays_.push_back({std::move(name), type, components, pointCount_, std::move(values)});
}
void VtkPolyData::cellArray(std::string name, VtkType type, int components, VtkValues values) {
  cellArrays_.push_back({std::move(name), type, components, cellCount_, std::move(values)});
}

void VtkPolyData::write(const std::filesystem::path& file) const {
  for (const auto* arrays : {&pointArrays_, &cellArrays_})
    for (const Array& a : *arrays)
      if (a.count != (arrays == &pointArrays_ ? pointCount_ : cellCount_))
        throw std::logic_error(fmt::format("VtkPolyData: array {} has the wrong size", a.name));
  const std::vector<const Array*> order = appendOrder();
  std::string xml;
  std::uint64_t offset = 0;
  auto declare = [&](const Array& a, const std::string& indent) {
    xml += fmt::format(
        "{}<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"appended\" "
        "offset=\"{}\"/>\n",
        indent, typeName(a.type), a.name, a.components, offset);
    offset += sizeof(std::uint64_t) + a.bytes();
  };
  xml += "<?xml version=\"1.0\"?>\n";
  xml +=
      "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n  <PolyData>\n";
  xml += fmt::format(
      "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"{}\" "
      "NumberOfStrips=\"0\" NumberOfPolys=\"{}\">\n",
      pointCount_, cellKind_ == CellKind::vertices ? cellCount_ : 0,
      cellKind_ == CellKind::lines ? cellCount_ : 0,
      cellKind_ == CellKind::polygons ? cellCount_ : 0);
  xml += "      <PointData>\n";
  for (const Array& a : pointArrays_) declare(a, "        ");
  xml += "      </PointData>\n      <CellData>\n";
  for (const Array& a : cellArrays_) declare(a, "        ");
  xml += "      </CellData>\n      <Points>\n";
  declare(points_, "        ");
  xml += "      </Points>\n";
  const char* cellTag = cellKind_ == CellKind::vertices ? "Verts"
                        : cellKind_ == CellKind::lines  ? "Lines"
                                                        : "Polys";
  xml += fmt::format("      <{}>\n", cellTag);
  declare(connectivity_, "        ");
  declare(offsets_, "        ");
  xml += fmt::format("      </{}>\n", cellTag);
  xml += "    </Piece>\n  </PolyData>\n  <AppendedData encoding=\"raw\">\n   _";

  AtomicFile out(file);
  StreamSink sink(out.stream());
  sink.write(xml);
  for (const Array* a : order) {
    const std::uint64_t size = a->bytes();
    sink.write({reinterpret_cast<const char*>(&size), sizeof size});
    VtkValueWriter values(sink);
    if (a->values) a->values(values);
    values.flush();
    if (values.bytes() != size)
      throw std::logic_error(fmt::format("VtkPolyData: array {} wrote {} bytes of its {}", a->name,
                                         values.bytes(), size));
  }
  sink.write("\n  </AppendedData>\n</VTKFile>\n");
  out.commit();
}

// (the order in which write() declares them)
std::vector<const VtkPolyData::Array*> VtkPolyData::appendOrder() const {
  std::vector<const Array*> order;
  for (const Array& a : pointArrays_) order.push_back(&a);
  for (const Array& a : cellArrays_) order.push_back(&a);
  for (const Array* a : {&points_, &connectivity_, &offsets_}) order.push_back(a);
  return order;
}

void VtkPolyData::write(const std::filesystem::path& file, const Ranks& ranks) const {
  if (ranks.root()) return write(file);
  NullSink none;
  for (const Array* a : appendOrder()) {
    VtkValueWriter values(none);
    if (a->values) a->values(values);
  }
}

VtkValues vtkGathered(const Ranks& ranks, VtkValues own) {
  if (ranks.size() == 1) return own;
  return [&ranks, own = std::move(own)](VtkValueWriter& w) {
    StringSink mine;
    VtkValueWriter values(mine);
    own(values);
    values.flush();
    ranks.gatherToRoot(mine.bytes(), [&](std::string_view piece) { w.raw(piece); });
  };
}

void writePvd(const std::filesystem::path& file,
              const std::vector<std::pair<double, std::string>>& entries) {
  writePvd(file, entries, std::vector<int>(entries.size(), 0));
}

void writePvd(const std::filesystem::path& file,
              const std::vector<std::pair<double, std::string>>& entries,
              const std::vector<int>& parts) {
  std::string xml =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
      "byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (std::size_t k = 0; k < entries.size(); ++k)
    xml += fmt::format("    <DataSet timestep=\"{:.9g}\" part=\"{}\" file=\"{}\"/>\n",
                       entries[k].first, parts.at(k), entries[k].second);
  xml += "  </Collection>\n</VTKFile>\n";
  writeFileAtomically(file, xml);
}

}  // namespace demcrete
