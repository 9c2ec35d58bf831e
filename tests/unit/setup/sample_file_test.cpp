// Sample files: the demcrete sample format and the x y z r text round trip bit-exactly;
// truncated files, other versions, wrong counts and bad rows are refused with one line
// naming the file and what is wrong; YADE's SpherePack text imports.
#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "core/random.hpp"
#include "setup/sample_file.hpp"

namespace demcrete {
namespace {

std::filesystem::path tempFile(const std::string& name) {
  static int counter = 0;
  return std::filesystem::temp_directory_path() /
         ("demcrete_sample_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) +
          "_" + name);
}

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeText(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file) << text;
}

// doubles that stress a text round trip: many digits, tiny, huge, negative zero
Sample awkwardSample() {
  Sample s;
  s.box = {{-0.1, 0, 1.0 / 3.0}, {0.07, 0.14000000000000001, 0.5}};
  s.seed = 18446744073709551615ULL;  // the largest seed
  Random random(7);
  for (int i = 0; i < 200; ++i) {
    s.position.push_back({random.uniform(-1, 1), random.uniform(0, 1e-9), random.uniform()});
    s.radius.push_back(random.uniform(1e-3, 3e-3));
  }
  s.position.push_back(
      {-0.0, std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max()});
  s.radius.push_back(std::numeric_limits<double>::min());
  s.position.push_back({0.1, 1.0 / 3.0, 2.0 / 3.0});
  s.radius.push_back(0.1 + 0.2);
  return s;
}

void expectSameBits(const Sample& a, const Sample& b) {
  ASSERT_EQ(a.size(), b.size());
  auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(bits(a.position[i].x), bits(b.position[i].x)) << i;
    ASSERT_EQ(bits(a.position[i].y), bits(b.position[i].y)) << i;
    ASSERT_EQ(bits(a.position[i].z), bits(b.position[i].z)) << i;
    ASSERT_EQ(bits(a.radius[i]), bits(b.radius[i])) << i;
  }
}

// the message of reading `file`, or "" when it reads
std::string errorReading(const std::filesystem::path& file) {
  try {
    readSample(file);
  } catch (const SampleFileError& e) {
    return e.what();
  }
  return "";
}

void expectRefused(const std::string& text, const std::vector<std::string>& parts) {
  const auto file = tempFile("bad.sample");
  writeText(file, text);
  const std::string message = errorReading(file);
  ASSERT_FALSE(message.empty()) << "accepted:\n" << text.substr(0, 300);
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_NE(message.find(file.string()), std::string::npos) << message;
  for (const std::string& part : parts) EXPECT_NE(message.find(part), std::string::npos) << message;
}

// a good file of three spheres
const std::string header = "demcrete-sample 1\nbox 0 0 0 1 2 1\nseed 5\n";
const std::string rows = "0.5 0.5 0.5 0.1\n0.5 1.0 0.5 0.1\n0.5 1.5 0.5 0.2\n";
const std::string good = header + "count 3\n" + rows + "end\n";

TEST(SampleFile, RoundTripsBitExactly) {
  const Sample s = awkwardSample();
  const auto file = tempFile("round.sample");
  writeSample(file, s);
  const Sample back = readSample(file);
  expectSameBits(s, back);
  EXPECT_EQ(back.seed, s.seed);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(back.box.lo.z), std::bit_cast<std::uint64_t>(1.0 / 3.0));
  EXPECT_EQ(back.box.hi, s.box.hi);
  // and writing it again gives the same file
  const auto again = tempFile("again.sample");
  writeSample(again, back);
  EXPECT_EQ(readText(file), readText(again));
}

TEST(SampleFile, DocumentedLayout) {
  const auto file = tempFile("layout.sample");
  writeText(file, good);
  const Sample s = readSample(file);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s.seed, 5u);
  EXPECT_EQ(s.box.hi, (Vec3{1, 2, 1}));
  EXPECT_EQ(s.position[2], (Vec3{0.5, 1.5, 0.5}));
  EXPECT_EQ(s.radius[2], 0.2);
  // written back with %.17g
  writeSample(file, s);
  EXPECT_EQ(readText(file), header +
                                "count 3\n0.5 0.5 0.5 0.10000000000000001\n"
                                "0.5 1 0.5 0.10000000000000001\n"
                                "0.5 1.5 0.5 0.20000000000000001\nend\n");
}

TEST(SampleFile, RefusesTruncatedFiles) {
  expectRefused(good.substr(0, good.size() - 4), {"truncated", "no 'end' line after the 3"});
  expectRefused(header + "count 3\n" + rows.substr(0, 32), {"truncated", "2 of the 3 spheres"});
  // cut inside a row: the last line has no line end
  expectRefused(header + "count 3\n" + rows.substr(0, 24), {"truncated", "inside sphere 2 of 3"});
  expectRefused(header, {"truncated", "'count'"});
  expectRefused("", {"empty file"});
  // a count the file cannot hold is refused before anything is allocated (found by fuzzing)
  expectRefused(header + "count 400752821041379330\n" + rows,
                {"count 400752821041379330", "more spheres than the file's", "bytes can hold"});
}

TEST(SampleFile, ShapesRoundTripAsVersion2) {
  for (const SampleShape& shape : {SampleShape{ShapeKind::cylinder, 1, 0.07, 0.14},
                                   SampleShape{ShapeKind::disc, 2, 1.0 / 3.0, 0.035}}) {
    Sample s = awkwardSample();
    s.box = {{0, 0, 0}, {shape.diameter, shape.diameter, shape.diameter}};
    component(s.box.hi, shape.axis) = shape.length;
    s.shape = shape;
    const auto file = tempFile("shape.sample");
    writeSample(file, s);
    const std::string text = readText(file);
    EXPECT_EQ(text.substr(0, 18), "demcrete-sample 2\n");
    EXPECT_NE(text.find(shape.kind == ShapeKind::disc ? "\nshape disc z 0.33333333333333331 "
                                                      : "\nshape cylinder y 0.070000000000000007 "),
              std::string::npos)
        << text.substr(0, 200);
    const Sample back = readSample(file);
    expectSameBits(s, back);
    EXPECT_EQ(back.shape, shape);
    EXPECT_EQ(back.box.hi, s.box.hi);
  }
}

TEST(SampleFile, ReadsVersion1AsABoxAndWritesABoxAsVersion1) {
  const auto file = tempFile("old.sample");
  writeText(file, good);  // version 1: no shape line
  const Sample s = readSample(file);
  EXPECT_EQ(s.shape, SampleShape{});
  writeSample(file, s);
  EXPECT_EQ(readText(file).substr(0, 18), "demcrete-sample 1\n");
  // version 2 with a box
  std::string box2 = good;
  box2.replace(0, 17, "demcrete-sample 2");
  box2.insert(box2.find("seed"), "shape box\n");
  writeText(file, box2);
  EXPECT_EQ(readSample(file).shape, SampleShape{});
}

TEST(SampleFile, RefusesBadShapeLines) {
  const std::string v2 = "demcrete-sample 2\nbox 0 0 0 1 2 1\n";
  const std::string rest = "seed 5\ncount 3\n" + rows + "end\n";
  expectRefused(v2 + rest, {"line 3", "expected 'shape box' or"});
  expectRefused(v2 + "shape cone y 1 2\n" + rest, {"line 3", "'shape cone y 1 2'"});
  expectRefused(v2 + "shape cylinder w 1 2\n" + rest, {"line 3", "axis w", "x, y or z"});
  expectRefused(v2 + "shape cylinder y 1 -2\n" + rest, {"length -2", "> 0"});
  expectRefused(v2 + "shape cylinder y 1.5 2\n" + rest, {"does not fit its box"});
  expectRefused(v2 + "shape disc y 1 2.5\n" + rest, {"does not fit its box"});
  expectRefused(v2, {"truncated", "'shape'"});
}

TEST(SampleFile, RefusesOtherVersionsAndFormats) {
  std::string v3 = good;
  v3.replace(0, 17, "demcrete-sample 3");
  expectRefused(v3, {"version 3", "reads versions 1 and 2"});
  expectRefused("0.5 0.5 0.5 0.1\n", {"not a demcrete sample", "line 1"});
  expectRefused("demcrete-sample 1\nseed 5\n", {"line 2", "expected 'box"});
}

TEST(SampleFile, RefusesWrongCounts) {
  expectRefused(header + "count 4\n" + rows + "end\n",
                {"wrong count", "'count' says 4 spheres, 'end' comes after 3"});
  expectRefused(header + "count 2\n" + rows + "end\n",
                {"line 7", "wrong count", "more sphere rows than the 2"});
  expectRefused(header + "count -1\n" + rows + "end\n", {"count -1"});
}

TEST(SampleFile, RefusesBadRows) {
  expectRefused(header + "count 3\n0.5 0.5 0.5 0.1\n0.5 1.0 0.5\n0.5 1.5 0.5 0.2\nend\n",
                {"line 6", "expected a sphere"});
  expectRefused(header + "count 3\n0.5 0.5 0.5 -0.1\n" + rows.substr(16) + "end\n",
                {"line 5", "R > 0"});
  expectRefused(header + "count 3\n0.5 nan 0.5 0.1\n" + rows.substr(16) + "end\n", {"line 5"});
  expectRefused(good + "0.5 0.5 0.5 0.1\n", {"line 9", "text after 'end'"});
  expectRefused("demcrete-sample 1\nbox 0 0 0 1 -2 1\nseed 5\ncount 0\nend\n",
                {"line 2", "upper corner"});
}

TEST(SphereText, ExportImportRoundTripsBitExactly) {
  const Sample s = awkwardSample();
  const auto file = tempFile("spheres.txt");
  exportSphereText(file, s);
  const Sample back = importSphereText(file, s.box);
  expectSameBits(s, back);
  EXPECT_EQ(back.box.lo, s.box.lo);
  EXPECT_EQ(back.seed, 0u);
  const std::string text = readText(file);
  EXPECT_EQ(text.substr(text.rfind('\n', text.size() - 2) + 1),
            "0.10000000000000001 0.33333333333333331 0.66666666666666663 "
            "0.30000000000000004\n");
}

TEST(SphereText, ImportsYadeSpherePackText) {
  const auto file = tempFile("yade.spheres");
  writeText(file,
            "# made by YADE\n0.1 0.2 0.3 0.05 -1\n\n0.3 0.2 0.3 0.1 -1\r\n#end\n0.2 0.5 0.2 0.1\n");
  const Sample s = importSphereText(file);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s.position[1], (Vec3{0.3, 0.2, 0.3}));
  EXPECT_EQ(s.radius[1], 0.1);
  // the box is the spheres' bounding box
  EXPECT_DOUBLE_EQ(s.box.lo.x, 0.05);
  EXPECT_DOUBLE_EQ(s.box.lo.y, 0.1);
  EXPECT_DOUBLE_EQ(s.box.hi.x, 0.4);
  EXPECT_DOUBLE_EQ(s.box.hi.y, 0.6);
  EXPECT_DOUBLE_EQ(s.box.hi.z, 0.4);
}

TEST(SphereText, RefusesClumpsAndBadLines) {
  auto message = [](const std::string& text) {
    const auto file = tempFile("bad.txt");
    writeText(file, text);
    try {
      importSphereText(file);
    } catch (const SampleFileError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("0.1 0.2 0.3 0.05 -1\n0.1 0.2 0.3 0.05 4\n").find("line 2: clumpId 4"),
            std::string::npos);
  EXPECT_NE(message("0.1 0.2 0.3\n").find("line 1: expected 'x y z r'"), std::string::npos);
  EXPECT_NE(message("0.1 0.2 0.3 0.1 -1 7\n").find("line 1"), std::string::npos);
  EXPECT_NE(message("# nothing\n").find("no spheres"), std::string::npos);
  EXPECT_NE(message("").find("no spheres"), std::string::npos);
}

}  // namespace
}  // namespace demcrete
