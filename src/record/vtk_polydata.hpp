#pragma once
// VtkPolyData: a VTK XML PolyData file (.vtp, version 1.0, little endian, UInt64 headers)
// with its arrays in raw binary appended data, as ParaView reads it. Points, then either
// vertices (one per point), lines (pairs of point indices) or triangles (triples), and named
// point and cell arrays. Written atomically (record/atomic_file.hpp). The format: docs.vtk.org "VTK
// XML file formats".
//
// An array is its count and a function that writes its values in order as the file is
// written (VtkValues), so that a snapshot of 10^6 spheres and their links is streamed from
// the simulation to the file and never held in memory; the ones given as vectors are kept
// until then. write() checks that each function wrote its count (std::logic_error).
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/ranks.hpp"
#include "core/vec3.hpp"
#include "record/byte_sink.hpp"

namespace demcrete {

// an array's values, written one by one (a piece of 64 KiB at a time to the file)
class VtkValueWriter {
 public:
  explicit VtkValueWriter(ByteSink& out) : out_(out) {}
  ~VtkValueWriter() = default;
  VtkValueWriter(const VtkValueWriter&) = delete;
  VtkValueWriter& operator=(const VtkValueWriter&) = delete;
  void f64(double v) { put(&v, sizeof v); }
  void i32(std::int32_t v) { put(&v, sizeof v); }
  void i64(std::int64_t v) { put(&v, sizeof v); }
  void vec3(const Vec3& v) {
    f64(v.x);
    f64(v.y);
    f64(v.z);
  }
  void raw(std::string_view bytes) { put(bytes.data(), bytes.size()); }
  void flush();
  std::uint64_t bytes() const { return written_ + buffer_.size(); }

 private:
  void put(const void* v, std::size_t n);
  ByteSink& out_;
  std::string buffer_;
  std::uint64_t written_ = 0;
};

enum class VtkType { float64, int32, int64 };
using VtkValues = std::function<void(VtkValueWriter&)>;

class VtkPolyData {
 public:
  explicit VtkPolyData(std::vector<Vec3> points);
  // `count` points, their positions written by `positions` (vec3 each)
  VtkPolyData(std::size_t count, VtkValues positions);

  // one vertex cell per point (spheres)
  void verticesForAllPoints();
  // one line cell per pair of point indices (interactions)
  void lines(std::vector<std::int64_t> from, std::vector<std::int64_t> to);
  // `count` lines, their two ends written by `ends` (i64 from, i64 to, for each line)
  void lines(std::size_t count, VtkValues ends);
  // one polygon cell per triple of point indices (a mesh's triangles)
  void triangles(const std::vector<std::array<std::int64_t, 3>>& corners);

  void pointArray(std::string name, std::vector<double> values);
  void pointArray(std::string name, std::vector<Vec3> values);
  void pointArray(std::string name, std::vector<std::int32_t> values);
  void cellArray(std::string name, std::vector<double> values);
  void cellArray(std::string name, std::vector<Vec3> values);
  void cellArray(std::string name, std::vector<std::int32_t> values);
  // one value of `components` of `type` per point (cell), written by `values`; a cell array
  // takes the cell count the cells were given, so it comes after them
  void pointArray(std::string name, VtkType type, int components, VtkValues values);
  void cellArray(std::string name, VtkType type, int components, VtkValues values);

  std::size_t points() const { return pointCount_; }
  std::size_t cells() const { return cellCount_; }
  void write(const std::filesystem::path& file) const;
  // the file written by rank 0 of `ranks`, its counts over every rank; the other ranks call
  // the arrays' functions in the file's order as it is written, so that each array gathered
  // from the ranks (vtkGathered) gives rank 0 their values (a collective)
  void write(const std::filesystem::path& file, const Ranks& ranks) const;

 private:
  struct Array {
    std::string name;
    VtkType type = VtkType::float64;
    int components = 1;
    std::uint64_t count = 0;  // values of `components` each
    VtkValues values;
    std::uint64_t bytes() const;
  };
  template <class T>
  static Array kept(std::string name, std::vector<T> values);
  std::vector<const Array*> appendOrder() const;  // the arrays in the file's order

  std::size_t pointCount_ = 0;
  Array points_;
  enum class CellKind { vertices, lines, polygons };
  CellKind cellKind_ = CellKind::lines;
  Array connectivity_{"connectivity", VtkType::int64, 1, 0, {}};
  Array offsets_{"offsets", VtkType::int64, 1, 0, {}};
  std::size_t cellCount_ = 0;
  std::vector<Array> pointArrays_, cellArrays_;
};

// an array's values spread over the ranks: each rank's `own` in rank order, to rank 0 a piece
// at a time (a run's own spheres in gid order: sim/domain.hpp); on one rank, `own` itself.
// On several, each rank holds its own part of one array at a time.
VtkValues vtkGathered(const Ranks& ranks, VtkValues own);

// a .pvd collection: one dataset per (time, file), files relative to the .pvd's folder
void writePvd(const std::filesystem::path& file,
              const std::vector<std::pair<double, std::string>>& entries);
// the same with a part per entry (several datasets of one time: the bodies)
void writePvd(const std::filesystem::path& file,
              const std::vector<std::pair<double, std::string>>& entries,
              const std::vector<int>& parts);

}  // namespace demcrete
