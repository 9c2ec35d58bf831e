// A mesh for ParaView: the unit cube's 12 triangles as polygon cells with a force and a normal
// per triangle, read back from the file's appended data.
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../detect/mesh_shapes.hpp"
#include "record/mesh_polydata.hpp"

namespace demcrete {
namespace {

// the appended arrays, in file order: each a UInt64 byte count and the bytes
std::vector<std::string> appendedArrays(const std::string& file, std::string& xml) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  const std::string bytes = s.str();
  const std::string mark = "<AppendedData encoding=\"raw\">\n   _";
  const std::size_t begin = bytes.find(mark);
  xml = bytes.substr(0, begin);
  std::vector<std::string> arrays;
  for (std::size_t at = begin + mark.size(); at + sizeof(std::uint64_t) < bytes.size();) {
    std::uint64_t size = 0;
    std::memcpy(&size, bytes.data() + at, sizeof size);
    at += sizeof size;
    if (at + size > bytes.size()) break;
    arrays.push_back(bytes.substr(at, size));
    at += size;
  }
  return arrays;
}

template <class T>
std::vector<T> valuesOf(const std::string& bytes) {
  std::vector<T> v(bytes.size() / sizeof(T));
  std::memcpy(v.data(), bytes.data(), v.size() * sizeof(T));
  return v;
}

TEST(MeshPolyData, TrianglesWithTheirForcesAndNormals) {
  const TriangleMesh cube = test::unitCube();
  std::vector<Vec3> force;
  for (int t = 0; t < 12; ++t) force.push_back({double(t), -0.5 * t, 1e-3});
  const std::string file = (std::filesystem::temp_directory_path() /
                            ("demcrete_mesh_" + std::to_string(::getpid()) + ".vtp"))
                               .string();
  meshPolyData(cube, force).write(file);

  std::string xml;
  const std::vector<std::string> arrays = appendedArrays(file, xml);
  std::filesystem::remove(file);
  EXPECT_NE(xml.find("NumberOfPoints=\"8\" NumberOfVerts=\"0\" NumberOfLines=\"0\" "
                     "NumberOfStrips=\"0\" NumberOfPolys=\"12\""),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<Polys>"), std::string::npos);
  EXPECT_NE(xml.find("Name=\"force\" NumberOfComponents=\"3\""), std::string::npos);
  // force, normal (cell data), points, connectivity, offsets
  ASSERT_EQ(arrays.size(), 5u);
  const std::vector<double> f = valuesOf<double>(arrays[0]), n = valuesOf<double>(arrays[1]);
  ASSERT_EQ(f.size(), 36u);
  ASSERT_EQ(n.size(), 36u);
  for (int t = 0; t < 12; ++t) {
    EXPECT_EQ(f[3 * t], force[t].x);
    EXPECT_EQ(f[3 * t + 1], force[t].y);
  }
  // the bottom face's triangles point down, the top's up
  EXPECT_EQ((std::vector<double>(n.begin(), n.begin() + 3)), (std::vector<double>{0, 0, -1}));
  EXPECT_EQ((std::vector<double>(n.begin() + 6, n.begin() + 9)), (std::vector<double>{0, 0, 1}));
  const std::vector<std::int64_t> corners = valuesOf<std::int64_t>(arrays[3]);
  const std::vector<std::int64_t> offsets = valuesOf<std::int64_t>(arrays[4]);
  ASSERT_EQ(corners.size(), 36u);
  ASSERT_EQ(offsets.size(), 12u);
  for (int t = 0; t < 12; ++t) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(corners[3 * t + k], cube.triangle[t][k]);
    EXPECT_EQ(offsets[t], 3 * (t + 1));
  }
  EXPECT_THROW(meshPolyData(cube, {}), std::invalid_argument);
}

}  // namespace
}  // namespace demcrete
