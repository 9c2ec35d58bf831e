#include "record/vtk_polydata.hpp"

#include <bit>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

#include "record/atomic_file.hpp"

namespace demcrete {

static_assert(std::endian::native == std::endian::little, "VTK output is written little endian");

namespace {

template <class T>
std::vector<char> bytesOf(const T* data, std::size_t count) {
  std::vector<char> out(count * sizeof(T));
  if (count) std::memcpy(out.data(), data, out.size());
  return out;
}

}  // namespace

VtkPolyData::VtkPolyData(std::vector<Vec3> points) : points_(std::move(points)) {}

void VtkPolyData::verticesForAllPoints() {
  cellKind_ = CellKind::vertices;
  connectivity_.resize(points_.size());
  offsets_.resize(points_.size());
  for (std::size_t i = 0; i < points_.size(); ++i) {
    connectivity_[i] = std::int64_t(i);
    offsets_[i] = std::int64_t(i + 1);
  }
  cellCount_ = points_.size();
}

void VtkPolyData::lines(std::vector<std::int64_t> from, std::vector<std::int64_t> to) {
  if (from.size() != to.size()) throw std::logic_error("VtkPolyData::lines: unequal ends");
  cellKind_ = CellKind::lines;
  connectivity_.clear();
  offsets_.clear();
  for (std::size_t k = 0; k < from.size(); ++k) {
    connectivity_.push_back(from[k]);
    connectivity_.push_back(to[k]);
    offsets_.push_back(std::int64_t(2 * (k + 1)));
  }
  cellCount_ = from.size();
}

void VtkPolyData::triangles(const std::vector<std::array<std::int64_t, 3>>& corners) {
  cellKind_ = CellKind::polygons;
  connectivity_.clear();
  offsets_.clear();
  for (std::size_t k = 0; k < corners.size(); ++k) {
    connectivity_.insert(connectivity_.end(), corners[k].begin(), corners[k].end());
    offsets_.push_back(std::int64_t(3 * (k + 1)));
  }
  cellCount_ = corners.size();
}

VtkPolyData::Array VtkPolyData::make(std::string name, const std::vector<double>& v) {
  return {std::move(name), "Float64", 1, bytesOf(v.data(), v.size())};
}
VtkPolyData::Array VtkPolyData::make(std::string name, const std::vector<Vec3>& v) {
  std::vector<double> flat;
  flat.reserve(3 * v.size());
  for (const Vec3& x : v) flat.insert(flat.end(), {x.x, x.y, x.z});
  return {std::move(name), "Float64", 3, bytesOf(flat.data(), flat.size())};
}
VtkPolyData::Array VtkPolyData::make(std::string name, const std::vector<std::int32_t>& v) {
  return {std::move(name), "Int32", 1, bytesOf(v.data(), v.size())};
}
VtkPolyData::Array VtkPolyData::make(std::string name, const std::vector<std::int64_t>& v) {
  return {std::move(name), "Int64", 1, bytesOf(v.data(), v.size())};
}

void VtkPolyData::pointArray(std::string name, std::vector<double> values) {
  pointArrays_.push_back(make(std::move(name), values));
}
void VtkPolyData::pointArray(std::string name, std::vector<Vec3> values) {
  pointArrays_.push_back(make(std::move(name), values));
}
void VtkPolyData::pointArray(std::string name, std::vector<std::int32_t> values) {
  pointArrays_.push_back(make(std::move(name), values));
}
void VtkPolyData::cellArray(std::string name, std::vector<double> values) {
  cellArrays_.push_back(make(std::move(name), values));
}
void VtkPolyData::cellArray(std::string name, std::vector<Vec3> values) {
  cellArrays_.push_back(make(std::move(name), values));
}
void VtkPolyData::cellArray(std::string name, std::vector<std::int32_t> values) {
  cellArrays_.push_back(make(std::move(name), values));
}

void VtkPolyData::write(const std::filesystem::path& file) const {
  for (const auto* arrays : {&pointArrays_, &cellArrays_})
    for (const Array& a : *arrays) {
      const std::size_t expected = (arrays == &pointArrays_ ? points_.size() : cellCount_) *
                                   std::size_t(a.components) * (a.type == "Int32" ? 4 : 8);
      if (a.bytes.size() != expected)
        throw std::logic_error(fmt::format("VtkPolyData: array {} has the wrong size", a.name));
    }
  std::vector<const Array*> order;  // appended in this order
  const Array points = make("Points", points_);
  const Array connectivity = make("connectivity", connectivity_);
  const Array offsets = make("offsets", offsets_);
  std::string xml;
  std::uint64_t offset = 0;
  auto declare = [&](const Array& a, const std::string& indent) {
    xml += fmt::format(
        "{}<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"appended\" "
        "offset=\"{}\"/>\n",
        indent, a.type, a.name, a.components, offset);
    offset += sizeof(std::uint64_t) + a.bytes.size();
    order.push_back(&a);
  };
  xml += "<?xml version=\"1.0\"?>\n";
  xml +=
      "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n  <PolyData>\n";
  xml += fmt::format(
      "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"{}\" "
      "NumberOfStrips=\"0\" NumberOfPolys=\"{}\">\n",
      points_.size(), cellKind_ == CellKind::vertices ? cellCount_ : 0,
      cellKind_ == CellKind::lines ? cellCount_ : 0,
      cellKind_ == CellKind::polygons ? cellCount_ : 0);
  xml += "      <PointData>\n";
  for (const Array& a : pointArrays_) declare(a, "        ");
  xml += "      </PointData>\n      <CellData>\n";
  for (const Array& a : cellArrays_) declare(a, "        ");
  xml += "      </CellData>\n      <Points>\n";
  declare(points, "        ");
  xml += "      </Points>\n";
  const char* cellTag = cellKind_ == CellKind::vertices ? "Verts"
                        : cellKind_ == CellKind::lines  ? "Lines"
                                                        : "Polys";
  xml += fmt::format("      <{}>\n", cellTag);
  declare(connectivity, "        ");
  declare(offsets, "        ");
  xml += fmt::format("      </{}>\n", cellTag);
  xml += "    </Piece>\n  </PolyData>\n  <AppendedData encoding=\"raw\">\n   _";

  AtomicFile out(file);
  std::ofstream& s = out.stream();
  s.write(xml.data(), std::streamsize(xml.size()));
  for (const Array* a : order) {
    const std::uint64_t size = a->bytes.size();
    s.write(reinterpret_cast<const char*>(&size), sizeof size);
    s.write(a->bytes.data(), std::streamsize(a->bytes.size()));
  }
  const std::string tail = "\n  </AppendedData>\n</VTKFile>\n";
  s.write(tail.data(), std::streamsize(tail.size()));
  out.commit();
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
