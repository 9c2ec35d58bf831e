// STL files: binary and ASCII round trips with welded vertices, a binary file whose header
// begins with "solid", millimetres to metres, and one-line errors naming the key and the
// file for a missing file, bad content, no triangles, a degenerate triangle, an open mesh;
// truncated and random bytes are refused, never a crash.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "../detect/mesh_shapes.hpp"
#include "config_errors.hpp"
#include "core/random.hpp"
#include "detect/mesh_topology.hpp"
#include "setup/stl_file.hpp"

namespace demcrete {
namespace {

using test::errorOf;
using test::expectMessage;

std::string tempFile(const std::string& name) {
  static int counter = 0;
  return (std::filesystem::temp_directory_path() /
          ("demcrete_stl_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) +
           "_" + name))
      .string();
}

std::string readBytes(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeBytes(const std::string& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary) << bytes;
}

// an edge of a cube of 2 mm at (1, 2, 3) mm: every coordinate exact in single precision
TriangleMesh cubeInMillimetres() {
  TriangleMesh m = test::unitCube();
  for (Vec3& v : m.vertex) v = 2.0 * v + Vec3{1, 2, 3};
  return m;
}

void expectSameMesh(const TriangleMesh& read, const TriangleMesh& written, double scale) {
  ASSERT_EQ(read.triangle.size(), written.triangle.size());
  ASSERT_EQ(read.vertex.size(), written.vertex.size());  // 36 corners welded into 8
  for (std::size_t t = 0; t < read.triangle.size(); ++t)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(read.vertex[read.triangle[t][k]], written.vertex[written.triangle[t][k]] * scale);
}

TEST(StlFile, BinaryAndAsciiRoundTripWithWeldedVertices) {
  const TriangleMesh cube = cubeInMillimetres();
  for (StlFormat format : {StlFormat::binary, StlFormat::ascii}) {
    const std::string file = tempFile("cube.stl");
    writeStl(file, cube, format);
    const TriangleMesh read = readStl(file, "body.mesh");
    expectSameMesh(read, cube, 1.0);
    EXPECT_TRUE(isClosed(read));
    EXPECT_NO_THROW(requireClosed(read, "body.mesh", file));
    std::filesystem::remove(file);
  }
}

TEST(StlFile, ScaleTurnsMillimetresIntoMetres) {
  const std::string file = tempFile("mm.stl");
  writeStl(file, cubeInMillimetres(), StlFormat::ascii);
  expectSameMesh(readStl(file, "mesh", 1e-3), cubeInMillimetres(), 1e-3);
  expectMessage(errorOf([&] { readStl(file, "mesh", 0.0); }), "scale 0", {"mesh", file, "scale"});
}

TEST(StlFile, ABinaryFileWhoseHeaderSaysSolidIsReadAsBinary) {
  const std::string file = tempFile("solid_header.stl");
  writeStl(file, cubeInMillimetres(), StlFormat::binary, "solid cube exported by a CAD tool");
  ASSERT_EQ(readBytes(file).substr(0, 5), "solid");
  expectSameMesh(readStl(file), cubeInMillimetres(), 1.0);
}

TEST(StlFile, AsciiInAnyCaseWithSeveralSolids) {
  const std::string file = tempFile("two_solids.stl");
  writeBytes(file,
             "SOLID a\n FACET NORMAL 0 0 1\n OUTER LOOP\n VERTEX 0 0 0\n VERTEX 1 0 0\n"
             " VERTEX 0 1 0\n ENDLOOP\n ENDFACET\nENDSOLID a\n"
             "solid b\n facet normal 0 0 1\n outer loop\n vertex 1 0 0\n vertex +1 1 0\n"
             " vertex 0 1e0 0\n endloop\n endfacet\nendsolid b\n");
  const TriangleMesh m = readStl(file);
  EXPECT_EQ(m.triangle.size(), 2u);
  EXPECT_EQ(m.vertex.size(), 4u);  // the shared diagonal's two corners welded
  EXPECT_EQ(m.vertex[3], (Vec3{1, 1, 0}));
}

TEST(StlFile, ErrorsNameTheKeyAndTheFile) {
  const std::string missing = tempFile("missing.stl");
  expectMessage(errorOf([&] { readStl(missing, "body[1].mesh"); }), missing,
                {"body[1].mesh", missing, "cannot open"});
  expectMessage(errorOf([&] { readStl(std::filesystem::temp_directory_path().string()); }),
                "a folder", {"folder"});

  auto refused = [&](const std::string& text, const std::vector<std::string>& parts) {
    const std::string file = tempFile("bad.stl");
    writeBytes(file, text);
    std::vector<std::string> all = parts;
    all.push_back(file);
    all.push_back("wall");
    expectMessage(errorOf([&] { readStl(file, "wall"); }), text, all);
  };
  refused("", {"neither binary STL"});
  refused("hello", {"neither binary STL"});
  refused("solid empty\nendsolid empty\n", {"no triangles"});
  refused("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 nan\n", {"line 4", "finite number"});
  refused("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n",
          {"line 6", "expected 'vertex'", "'endloop'"});
  refused(
      "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
      "endloop\nendfacet\n",
      {"expected 'facet' or 'endsolid'", "the end of the file"});
  // two equal corners, and three on one line
  refused(
      "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 0 0\n"
      "endloop\nendfacet\nendsolid\n",
      {"triangle 1", "degenerate", "1e-12"});
  refused(
      "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
      "endloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 1 0\n"
      "vertex 2 2 0\nendloop\nendfacet\nendsolid\n",
      {"triangle 2", "degenerate"});
}

TEST(StlFile, AnOpenMeshIsRefusedWhereAClosedSurfaceIsNeeded) {
  TriangleMesh cube = cubeInMillimetres();
  cube.triangle.pop_back();
  const std::string file = tempFile("open.stl");
  writeStl(file, cube, StlFormat::binary);
  const TriangleMesh read = readStl(file, "body.mesh");
  EXPECT_FALSE(isClosed(read));
  expectMessage(errorOf([&] { requireClosed(read, "body.mesh", file); }), file,
                {"body.mesh", file, "not a closed surface", "1 triangle(s)"});
}

TEST(StlFile, TruncatedOrRandomBytesAreRefusedNeverACrash) {
  const std::string whole = tempFile("whole.stl");
  writeStl(whole, cubeInMillimetres(), StlFormat::binary, "solid truncated");
  const std::string bytes = readBytes(whole);
  const std::string file = tempFile("cut.stl");
  // shorter lengths (all near the header, then a spread): the count no longer matches, and
  // the text is not STL
  constexpr std::size_t everyLength = 100, stride = 13;
  for (std::size_t n = 0; n < bytes.size(); n += n < everyLength ? 1 : stride) {
    writeBytes(file, bytes.substr(0, n));
    EXPECT_NE(errorOf([&] { readStl(file); }), "") << n << " bytes";
  }
  // random bytes, some behind "solid": refused or read, only ever by ConfigError
  constexpr int tries = 100, longest = 400;
  Random random(17);
  for (int k = 0; k < tries; ++k) {
    std::string junk = k % 2 ? "solid " : "";
    const int n = int(random.uniform() * longest);
    for (int i = 0; i < n; ++i) junk.push_back(char(int(random.uniform() * 256)));
    writeBytes(file, junk);
    EXPECT_NO_THROW(errorOf([&] { readStl(file); }));
  }
}

}  // namespace
}  // namespace demcrete
