#pragma once
// VtkPolyData: a VTK XML PolyData file (.vtp, version 1.0, little endian, UInt64 headers)
// with its arrays in raw binary appended data, as ParaView reads it. Points, then either
// vertices (one per point), lines (pairs of point indices) or triangles (triples), and named
// point and cell arrays. Written atomically (record/atomic_file.hpp). The format: docs.vtk.org "VTK
// XML file formats".
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/vec3.hpp"

namespace demcrete {

class VtkPolyData {
 public:
  explicit VtkPolyData(std::vector<Vec3> points);

  // one vertex cell per point (spheres)
  void verticesForAllPoints();
  // one line cell per pair of point indices (interactions)
  void lines(std::vector<std::int64_t> from, std::vector<std::int64_t> to);
  // one polygon cell per triple of point indices (a mesh's triangles)
  void triangles(const std::vector<std::array<std::int64_t, 3>>& corners);

  void pointArray(std::string name, std::vector<double> values);
  void pointArray(std::string name, std::vector<Vec3> values);
  void pointArray(std::string name, std::vector<std::int32_t> values);
  void cellArray(std::string name, std::vector<double> values);
  void cellArray(std::string name, std::vector<Vec3> values);
  void cellArray(std::string name, std::vector<std::int32_t> values);

  std::size_t points() const { return points_.size(); }
  std::size_t cells() const { return cellCount_; }
  void write(const std::filesystem::path& file) const;

 private:
  struct Array {
    std::string name, type;  // "Float64" | "Int32" | "Int64"
    int components = 1;
    std::vector<char> bytes;
  };
  static Array make(std::string name, const std::vector<double>& v);
  static Array make(std::string name, const std::vector<Vec3>& v);
  static Array make(std::string name, const std::vector<std::int32_t>& v);
  static Array make(std::string name, const std::vector<std::int64_t>& v);

  std::vector<Vec3> points_;
  enum class CellKind { vertices, lines, polygons };
  CellKind cellKind_ = CellKind::lines;
  std::vector<std::int64_t> connectivity_, offsets_;
  std::size_t cellCount_ = 0;
  std::vector<Array> pointArrays_, cellArrays_;
};

// a .pvd collection: one dataset per (time, file), files relative to the .pvd's folder
void writePvd(const std::filesystem::path& file,
              const std::vector<std::pair<double, std::string>>& entries);
// the same with a part per entry (several datasets of one time: the bodies)
void writePvd(const std::filesystem::path& file,
              const std::vector<std::pair<double, std::string>>& entries,
              const std::vector<int>& parts);

}  // namespace demcrete
