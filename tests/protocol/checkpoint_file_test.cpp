// The checkpoint file (docs/RELIABILITY.md): write, read, write gives the same bytes; a file
// cut anywhere, one bit flipped in any section, a foreign file or another version is refused
// with one line naming the section; the previous checkpoint stands in for a damaged one; the
// curve file is cut back to a checkpoint's length and refused when it was changed. On the
// 300-sphere pack, a few hundred steps of a tension test (in every build, sanitizers too).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <fstream>

#include "checkpoint_fixture.hpp"
#include "core/hash.hpp"
#include "record/durable_file.hpp"

namespace demcrete::test {
namespace {

namespace fs = std::filesystem;

// a tension test stopped at `step`
LabInMemory& stoppedAt(LabInMemory& lab, std::int64_t step) {
  lab.start();
  lab.runTo(step);
  return lab;
}

const std::string& checkpointAt150() {
  static const std::string bytes = [] {
    LabInMemory lab(tensionTest(), Material{}, tinyPack());
    return stoppedAt(lab, 150).checkpoint();
  }();
  return bytes;
}

// the refusal of the reader in memory, which the reader of a file must give too
std::string refusal(const std::string& bytes) {
  std::string memory, file;
  try {
    CheckpointReader reader(bytes);
  } catch (const FormatError& e) {
    memory = e.what();
  }
  const fs::path path =
      fs::temp_directory_path() / ("demcrete-refusal-" + std::to_string(::getpid()));
  std::ofstream(path, std::ios::binary) << bytes;
  try {
    CheckpointReader::fromFile(path);
  } catch (const FormatError& e) {
    file = e.what();
  }
  fs::remove(path);
  EXPECT_EQ(file, memory);
  return memory;
}

TEST(CheckpointFile, WriteReadWriteGivesTheSameBytes) {
  for (std::int64_t step : {0, 150}) {
    LabInMemory a(tensionTest(), Material{}, tinyPack());
    const std::string first = stoppedAt(a, step).checkpoint();
    LabInMemory b(tensionTest(), Material{}, tinyPack());
    b.resume(first);
    EXPECT_TRUE(b.checkpoint() == first) << "step " << step;
    EXPECT_EQ(b.hash(), a.hash()) << "step " << step;
  }
  // streamed to a file, the same bytes; resumed from it, the same state
  const fs::path file =
      fs::temp_directory_path() / ("demcrete-streamed-" + std::to_string(::getpid()));
  LabInMemory a(tensionTest(), Material{}, tinyPack());
  stoppedAt(a, 150);
  EXPECT_EQ(a.checkpointTo(file), checkpointAt150().size());
  EXPECT_TRUE(readWholeFile(file) == checkpointAt150());
  LabInMemory b(tensionTest(), Material{}, tinyPack());
  b.resumeFrom(file);
  EXPECT_EQ(b.hash(), a.hash());
  EXPECT_TRUE(b.checkpoint() == checkpointAt150());
  fs::remove(file);
  const std::vector<Span> spans = sectionsOf(checkpointAt150());
  ASSERT_EQ(spans.size(), 13u);
  EXPECT_EQ(spans.front().name, "identity");
  EXPECT_EQ(spans.back().name, "outputs");
  EXPECT_EQ(spans.back().end, checkpointAt150().size());
}

TEST(CheckpointFile, ACutFileIsRefusedNamingTheSection) {
  const std::string& file = checkpointAt150();
  for (std::size_t cut : {std::size_t(0), std::size_t(7), std::size_t(19)})
    EXPECT_NE(refusal(file.substr(0, cut)).find("header: truncated"), std::string::npos) << cut;
  const std::vector<Span> spans = sectionsOf(file);
  for (std::size_t k = 0; k < spans.size(); ++k) {
    const Span& s = spans[k];
    const std::string name = "section " + std::to_string(k + 1) + " \"" + s.name + "\"";
    // at its start it is missing, inside it it is cut
    for (std::size_t cut : {s.begin, s.begin + 1, (s.begin + s.end) / 2, s.end - 1}) {
      const std::string why = refusal(file.substr(0, cut));
      EXPECT_NE(why.find(name), std::string::npos) << "cut at " << cut << ": " << why;
      EXPECT_EQ(why.find('\n'), std::string::npos) << why;
    }
  }
  EXPECT_NE(refusal(file + "x").find("1 bytes more than its sections"), std::string::npos);
}

TEST(CheckpointFile, OneBitFlippedInAnySectionIsRefusedNamingIt) {
  const std::string& file = checkpointAt150();
  for (std::size_t at : {std::size_t(0), std::size_t(9), std::size_t(13), std::size_t(17)}) {
    std::string bad = file;
    bad[at] = char(bad[at] ^ 0x04);
    EXPECT_EQ(refusal(bad).rfind("header: ", 0), 0u) << at << ": " << refusal(bad);
  }
  const std::vector<Span> spans = sectionsOf(file);
  for (std::size_t k = 0; k < spans.size(); ++k) {
    const Span& s = spans[k];
    const std::string name = "section " + std::to_string(k + 1) + " \"" + s.name + "\"";
    // its name's length, its name, its length, its payload, its checksum
    for (std::size_t at :
         {s.begin, s.begin + 1, s.begin + 1 + s.name.size(), (s.begin + s.end) / 2, s.end - 1})
      for (int bit : {0, 7}) {
        std::string bad = file;
        bad[at] = char(bad[at] ^ (1 << bit));
        const std::string why = refusal(bad);
        EXPECT_EQ(why.rfind(name, 0), 0u) << "bit " << bit << " of byte " << at << ": " << why;
      }
  }
}

TEST(CheckpointFile, AForeignFileOrAnotherVersionIsRefused) {
  EXPECT_NE(refusal(std::string(4096, 'a')).find("not a demcrete checkpoint"), std::string::npos);
  std::string other = checkpointAt150();
  other[8] = 3;  // version 3 (before the servo's measured response), its header checksum fit
  const std::uint32_t crc = crc32(std::string_view(other).substr(0, 16));
  std::memcpy(other.data() + 16, &crc, 4);
  EXPECT_NE(refusal(other).find("format version 3; this demcrete reads version 7"),
            std::string::npos)
      << refusal(other);
}

// every byte of a payload is under its section's checksum: each one changed (every 211th)
// is refused, naming that section; with the checksums off, what reads the payloads refuses
// made-up values naming the section they are in, and what it takes runs
TEST(CheckpointFile, AnyByteChangedIsRefusedAndValuesOutOfRangeNameTheirSection) {
  const std::string& file = checkpointAt150();
  const std::vector<Span> spans = sectionsOf(file);
  std::size_t refused = 0, flips = 0;
  LabInMemory lab(tensionTest(), Material{}, tinyPack());
  CheckpointOutputs outputs;
  for (std::size_t k = 0; k < spans.size(); ++k) {
    const Span& s = spans[k];
    const std::string name = "section " + std::to_string(k + 1) + " \"" + s.name + "\"";
    for (std::size_t at = s.payload(); at + 4 < s.end; at += 211) {
      std::string bad = file;
      bad[at] = char(~bad[at]);
      ++flips;
      EXPECT_EQ(refusal(bad).rfind(name + ": checksum mismatch", 0), 0u) << at << refusal(bad);
      try {
        CheckpointReader reader(bad, false);
        reader.restore(lab.sim(), lab.runner(), outputs);
      } catch (const FormatError& e) {
        ++refused;
        EXPECT_EQ(std::string(e.what()).rfind(name, 0), 0u) << "byte " << at << ": " << e.what();
        continue;
      }
      try {
        for (int step = 0; step < 3 && !lab.runner().done(); ++step) lab.runner().advance();
      } catch (const std::runtime_error&) {  // the blow-up guard, on made-up values
      }
    }
  }
  std::printf("%zu of %zu changed bytes refused without checksums\n", refused, flips);
  EXPECT_GT(flips, 100u);
}

class CheckpointFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("demcrete-checkpoint-test-" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  void damage(const fs::path& file, std::size_t at) {
    std::string bytes = readWholeFile(file);
    bytes[at] = char(bytes[at] ^ 1);
    std::ofstream(file, std::ios::binary) << bytes;
  }
  fs::path dir;
};

TEST_F(CheckpointFolder, ThePreviousStandsInForADamagedOne) {
  const RunIdentity identity{1, 2, 3};  // the fixture's
  std::ofstream(dir / "curve.csv");     // as its checkpoints say: empty
  LabInMemory a(tensionTest(), Material{}, tinyPack());
  stoppedAt(a, 100);
  replaceKeepingPrevious(checkpointFile(dir), a.checkpoint());
  a.runTo(150);
  replaceKeepingPrevious(checkpointFile(dir), a.checkpoint());
  ASSERT_TRUE(fs::exists(previousOf(checkpointFile(dir))));

  // whole: the newest
  LabInMemory b(tensionTest(), Material{}, tinyPack());
  CheckpointOutputs outputs;
  EXPECT_EQ(resumeCheckpoint(dir, identity, b.sim(), b.runner(), outputs).step, 150);
  EXPECT_TRUE(inspectCheckpoint(dir, identity).usable);
  const CheckpointInfo other = inspectCheckpoint(dir, {9, 2, 3});
  EXPECT_FALSE(other.usable);
  EXPECT_NE(other.problem.find("another config"), std::string::npos) << other.problem;
  try {
    resumeCheckpoint(dir, {1, 9, 3}, b.sim(), b.runner(), outputs);
    ADD_FAILURE() << "another sample accepted";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("written for another sample"), std::string::npos);
  }

  // the newest damaged: the previous, with a warning naming the damage
  damage(checkpointFile(dir), 5000);
  LabInMemory c(tensionTest(), Material{}, tinyPack());
  const Resumed r = resumeCheckpoint(dir, identity, c.sim(), c.runner(), outputs);
  EXPECT_EQ(r.step, 100);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("checksum mismatch"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("resumed from"), std::string::npos) << r.warnings[0];

  // both damaged: one line naming both, nothing restored
  damage(previousOf(checkpointFile(dir)), 3000);
  try {
    resumeCheckpoint(dir, identity, c.sim(), c.runner(), outputs);
    ADD_FAILURE() << "two damaged checkpoints accepted";
  } catch (const CheckpointError& e) {
    const std::string why = e.what();
    EXPECT_NE(why.find("checkpoint: section"), std::string::npos) << why;
    EXPECT_NE(why.find("checkpoint.previous: section"), std::string::npos) << why;
    EXPECT_NE(why.find("nothing run"), std::string::npos) << why;
    EXPECT_EQ(why.find('\n'), std::string::npos) << why;
  }
  removeCheckpoints(dir);
  try {
    resumeCheckpoint(dir, identity, c.sim(), c.runner(), outputs);
    ADD_FAILURE() << "no checkpoint accepted";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("no checkpoint to resume from"), std::string::npos);
  }
}

TEST_F(CheckpointFolder, TheCurveIsCutBackToTheCheckpointAndRefusedWhenChanged) {
  const fs::path file = dir / "curve.csv";
  AppendFile curve = AppendFile::create(file);
  curve.append("a,b\n1,2\n");
  const std::uint64_t length = curve.length(), hash = curve.hash();
  curve.append("3,4\n5,");  // a torn row after the checkpoint
  curve.close();
  AppendFile resumed = AppendFile::resume(file, length, hash);
  resumed.append("3,4\n");
  resumed.close();
  EXPECT_EQ(readWholeFile(file), "a,b\n1,2\n3,4\n");
  EXPECT_THROW(AppendFile::resume(file, length + 100, hash), std::runtime_error);
  std::ofstream(file) << "a,b\n1,9\n3,4\n";
  try {
    AppendFile::resume(file, length, hash);
    ADD_FAILURE() << "a changed curve accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("changed since"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace demcrete::test
