// Files streamed, never whole in memory (record/binary_sections.hpp, record/durable_file.hpp,
// record/vtk_polydata.hpp): a file of sections streamed in two passes is byte for byte the
// one kept in memory; read from its file a window at a time it gives every value the memory
// reader gives, straddling windows, and the same refusals; a writer that writes otherwise
// the second time, a value written to a section already ended, a durable write of another
// size than announced are logic errors that leave the target as it was; the state hash's
// stream is FNV-1a of the names and payloads; a streamed VTK array is the vector's bytes.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "record/binary_sections.hpp"
#include "record/durable_file.hpp"
#include "record/vtk_polydata.hpp"
#include "sim/state_hash.hpp"

namespace demcrete {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> names = {"small", "large", "empty", "last"};

// sections of every kind of value; "large" is 3.4 windows of a file reader long, its f64s
// off the 8-byte grid so that some straddle the windows' edges
void writeSome(SectionWriter& w) {
  ByteWriter& a = w.add("small");
  a.u8(7);
  a.text("a name");
  a.flag(true);
  ByteWriter& b = w.add("large");
  b.u8(1);
  for (int k = 0; k < 28000; ++k) b.f64(0.5 * k + 1e-3);
  b.u32(0xDEADBEEF);
  w.add("empty");
  ByteWriter& d = w.add("last");
  d.list(std::vector<int>{3, 4, 5}, [&](int v) { d.i64(-v); });
  d.vec3({1, 2, 3});
}

void readSome(SectionReader& in) {
  ByteReader a = in.next("small");
  EXPECT_EQ(a.u8(), 7);
  EXPECT_EQ(a.text(), "a name");
  EXPECT_TRUE(a.flag());
  a.finish();
  ByteReader b = in.next("large");
  EXPECT_EQ(b.u8(), 1);
  for (int k = 0; k < 28000; ++k) ASSERT_EQ(b.f64(), 0.5 * k + 1e-3) << k;
  EXPECT_EQ(b.u32(), 0xDEADBEEF);
  b.finish();
  in.next("empty").finish();
  ByteReader d = in.next("last");
  EXPECT_EQ(d.count(8), 3u);
  for (int v : {3, 4, 5}) EXPECT_EQ(d.i64(), -v);
  EXPECT_EQ(d.vec3().z, 3.0);
  d.finish();
}

std::string inMemory() {
  SectionWriter w;
  writeSome(w);
  return w.file("TESTFILE", 2);
}

struct TempDir {
  TempDir() : dir(fs::temp_directory_path() / ("demcrete-stream-" + std::to_string(::getpid()))) {
    fs::create_directories(dir);
  }
  ~TempDir() { fs::remove_all(dir); }
  fs::path put(const std::string& name, const std::string& bytes) const {
    std::ofstream(dir / name, std::ios::binary) << bytes;
    return dir / name;
  }
  fs::path dir;
};

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// the refusal of both readers, which must be the same
std::string refusal(const std::string& bytes, const TempDir& tmp) {
  std::string memory, file;
  try {
    SectionReader in(std::string_view(bytes), "TESTFILE", 2, names);
    readSome(in);
  } catch (const FormatError& e) {
    memory = e.what();
  }
  try {
    SectionReader in = SectionReader::fromFile(tmp.put("bad", bytes), "TESTFILE", 2, names);
    readSome(in);
  } catch (const FormatError& e) {
    file = e.what();
  }
  EXPECT_EQ(memory, file);
  return file;
}

TEST(StreamedSections, TwoPassesGiveTheBytesKeptInMemory) {
  const std::string kept = inMemory();
  const SectionLayout layout = measureSections(writeSome);
  EXPECT_EQ(layout.names, names);
  EXPECT_EQ(layout.lengths[1], 1 + 28000 * 8 + 4);
  EXPECT_EQ(layout.lengths[2], 0u);
  EXPECT_EQ(layout.fileBytes, kept.size());
  StringSink out;
  writeSectionFile(out, "TESTFILE", 2, layout, writeSome);
  EXPECT_TRUE(out.bytes() == kept);
}

TEST(StreamedSections, AFileReadAWindowAtATimeGivesWhatMemoryGives) {
  const TempDir tmp;
  const std::string kept = inMemory();
  const fs::path file = tmp.put("sections", kept);
  SectionReader in = SectionReader::fromFile(file, "TESTFILE", 2, names);
  ByteReader out = in.section("last");  // out of order, before the others
  EXPECT_EQ(out.count(8), 3u);
  readSome(in);
  // cut, flipped or extended: the same one-line refusal from both readers
  for (std::size_t cut : {std::size_t(5), std::size_t(40), kept.size() / 2, kept.size() - 1})
    EXPECT_NE(refusal(kept.substr(0, cut), tmp).find("truncated"), std::string::npos) << cut;
  std::string flipped = kept;
  flipped[kept.size() / 2] ^= 0x10;
  EXPECT_EQ(refusal(flipped, tmp), "section 2 \"large\": checksum mismatch (damaged)");
  EXPECT_NE(refusal(kept + "xy", tmp).find("2 bytes more than its sections"), std::string::npos);
  EXPECT_THROW(SectionReader::fromFile(tmp.dir / "missing", "TESTFILE", 2, names),
               std::runtime_error);
}

TEST(StreamedSections, AWriterThatWritesOtherwiseTheSecondTimeIsALogicError) {
  int calls = 0;
  const WriteSections drifting = [&](SectionWriter& w) {
    writeSome(w);
    if (++calls == 2) w.add("last").u8(0);  // a byte more in the last section
  };
  const SectionLayout layout = measureSections(drifting);
  StringSink out;
  EXPECT_THROW(writeSectionFile(out, "TESTFILE", 2, layout, drifting), std::logic_error);
}

TEST(StreamedSections, AValueWrittenToASectionAlreadyEndedIsALogicError) {
  SectionHash hash;
  SectionWriter w(hash);
  ByteWriter& first = w.add("first");
  first.u8(1);
  w.add("second");
  EXPECT_THROW(first.u8(2), std::logic_error);
}

TEST(StreamedSections, TheStateHashStreamIsFnvOfNamesAndPayloads) {
  SectionHash hash;
  SectionWriter w(hash);
  writeSome(w);
  w.finish();
  SectionWriter kept;
  writeSome(kept);
  std::string all;
  const SectionLayout layout = measureSections(writeSome);
  // the payloads, read back from the file kept in memory
  const std::string file = kept.file("TESTFILE", 2);
  std::size_t at = 20;
  for (std::size_t k = 0; k < names.size(); ++k) {
    at += 1 + names[k].size() + 8;
    all += names[k] + file.substr(at, layout.lengths[k]);
    at += layout.lengths[k] + 4;
  }
  EXPECT_EQ(hash.hash(), fnv1a(all));
}

TEST(StreamedSections, ADurableWriteOfAnotherSizeThanAnnouncedLeavesTheTarget) {
  const TempDir tmp;
  const fs::path target = tmp.dir / "target";
  replaceKeepingPrevious(target, "before");
  EXPECT_THROW(replaceKeepingPrevious(target, 10, [](ByteSink& out) { out.write("nine byte"); }),
               std::logic_error);
  EXPECT_EQ(slurp(target), "before");
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(tmp.dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);  // no temporary left
  // streamed in pieces of any size, with the file's size announced: those bytes
  const std::string big(3 * 1024 * 1024 + 17, 'z');
  replaceKeepingPrevious(target, big.size(), [&](ByteSink& out) {
    for (std::size_t at = 0; at < big.size(); at += 100000) out.write(big.substr(at, 100000));
  });
  EXPECT_TRUE(slurp(target) == big);
  EXPECT_EQ(slurp(previousOf(target)), "before");
}

TEST(StreamedVtk, AStreamedArrayIsTheVectorsBytes) {
  const TempDir tmp;
  const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::vector<double> radius = {0.1, 0.2, 0.3, 0.4};
  VtkPolyData kept(points);
  kept.lines({0, 1, 2}, {1, 2, 3});
  kept.pointArray("radius", radius);
  kept.cellArray("state", std::vector<std::int32_t>{3, 4, 5});
  kept.write(tmp.dir / "kept.vtp");
  VtkPolyData streamed(points.size(), [&](VtkValueWriter& w) {
    for (const Vec3& x : points) w.vec3(x);
  });
  streamed.lines(3, [](VtkValueWriter& w) {
    for (int k = 0; k < 3; ++k) {
      w.i64(k);
      w.i64(k + 1);
    }
  });
  streamed.pointArray("radius", VtkType::float64, 1, [&](VtkValueWriter& w) {
    for (double r : radius) w.f64(r);
  });
  streamed.cellArray("state", VtkType::int32, 1, [](VtkValueWriter& w) {
    for (int s : {3, 4, 5}) w.i32(s);
  });
  streamed.write(tmp.dir / "streamed.vtp");
  EXPECT_TRUE(slurp(tmp.dir / "kept.vtp") == slurp(tmp.dir / "streamed.vtp"));
  // an array that writes fewer values than it has cells: refused, no file
  VtkPolyData wrong(points);
  wrong.verticesForAllPoints();
  wrong.pointArray("radius", VtkType::float64, 1, [](VtkValueWriter& w) { w.f64(1); });
  EXPECT_THROW(wrong.write(tmp.dir / "wrong.vtp"), std::logic_error);
  EXPECT_FALSE(fs::exists(tmp.dir / "wrong.vtp"));
}

}  // namespace
}  // namespace demcrete
