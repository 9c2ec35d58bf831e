// A checkpoint whose checksums fit but whose values do not fit the simulation and protocol it
// is restored onto (made up, or of another format's meaning): each refused with one line
// naming the section, before a count or an index the time loop or the analysis would trust
// is taken. The bodies, the link counts, the stages' rows and the stage under way.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "checkpoint_fixture.hpp"

namespace demcrete::test {
namespace {

// restored onto a fresh lab test of the same protocol: "" or the refusal
std::string restoreRefusal(const ProtocolConfig& protocol, const std::string& bytes) {
  LabInMemory lab(protocol, Material{}, tinyPack());
  try {
    lab.resume(bytes);
    return "";
  } catch (const FormatError& e) {
    return e.what();
  }
}

#define EXPECT_REFUSED(why, fragment) \
  EXPECT_NE((why).find(fragment), std::string::npos) << "refusal: \"" << (why) << "\""

// the bytes of a u64 at `at` replaced, every checksum made to fit
std::string withU64(const std::string& file, std::size_t at, std::uint64_t value) {
  std::string bad = file;
  std::memcpy(bad.data() + at, &value, 8);
  return withChecksums(bad);
}

std::uint64_t u64At(const std::string& file, std::size_t at) {
  std::uint64_t v = 0;
  std::memcpy(&v, file.data() + at, 8);
  return v;
}

TEST(CheckpointValues, BodiesMustBeThoseOfTheSimulation) {
  // five bodies (the last one and its controls gone): the time loop would read a sixth
  {
    LabInMemory lab(tensionTest(), Material{}, tinyPack());
    lab.start();
    lab.runTo(100);
    lab.sim().bodies.pop_back();
    lab.sim().bodyControls.pop_back();
    const std::string why = restoreRefusal(tensionTest(), lab.checkpoint());
    EXPECT_REFUSED(why, "section 3 \"bodies\": 5 bodies; this simulation has 6");
  }
  // a body driven by another goal, a body of another shape
  {
    LabInMemory lab(tensionTest(), Material{}, tinyPack());
    lab.start();
    lab.runTo(100);
    lab.sim().bodies[2].goal = BodyGoal::x;
    const std::string why = restoreRefusal(tensionTest(), lab.checkpoint());
    EXPECT_REFUSED(why,
                   "section 3 \"bodies\": body 2 of shape 0 and goal 0; this simulation's "
                   "is of shape 0 and goal 1");
  }
  {
    LabInMemory lab(tensionTest(), Material{}, tinyPack());
    lab.start();
    lab.runTo(100);
    lab.sim().bodies[4].shape = BodyShape::sphere;
    const std::string why = restoreRefusal(tensionTest(), lab.checkpoint());
    EXPECT_REFUSED(why, "section 3 \"bodies\": body 4 of shape 2");
  }
}

TEST(CheckpointValues, LinkCountsMustAddUp) {
  LabInMemory lab(tensionTest(), Material{}, tinyPack());
  lab.start();
  lab.runTo(100);
  const std::string good = lab.checkpoint();
  const std::vector<Span> spans = sectionsOf(good);
  // the initial link count (time loop: dt, critical dt, time, steps, reductions, removed, it)
  const std::size_t initial = spans[1].payload() + 48;
  EXPECT_REFUSED(restoreRefusal(tensionTest(), withU64(good, initial, u64At(good, initial) + 1)),
                 "section 2 \"time loop\": ");
  // links removed without their spheres knowing
  const std::size_t removed = spans[1].payload() + 40;
  EXPECT_REFUSED(restoreRefusal(tensionTest(), withU64(good, removed, 1)),
                 "section 4 \"particles\": 0 ends of removed links; 1 links were removed");
  // a link fewer than the sample has, none removed
  Links& links = lab.sim().links;
  links.a.pop_back();
  links.b.pop_back();
  links.state.resize(links.a.size());
  links.results.resize(links.a.size());
  EXPECT_REFUSED(restoreRefusal(tensionTest(), lab.checkpoint()), "section 5 \"links\": ");
  EXPECT_EQ(restoreRefusal(tensionTest(), good), "");
}

// two stages of 30 steps each
ProtocolConfig twoStages() {
  return protocolFromToml(
      "[protocol]\ntype = \"path\"\n"
      "[[protocol.stage]]\nname = \"a\"\naxial = { strain_rate = \"1 1/s\" }\n"
      "lateral = { fixed = true }\nuntil = { steps = 30 }\n"
      "[[protocol.stage]]\nname = \"b\"\naxial = { strain_rate = \"-1 1/s\" }\n"
      "lateral = { fixed = true }\nuntil = { steps = 30 }\n");
}

TEST(CheckpointValues, AStageEndedMustLieInTheLog) {
  for (const auto& [firstRow, rows] :
       {std::pair{std::numeric_limits<std::size_t>::max(), std::size_t(2)},  // wraps around
        std::pair{std::size_t(0), std::size_t(0)}, std::pair{std::size_t(1), std::size_t(100)}}) {
    LabInMemory lab(twoStages(), Material{}, tinyPack(), 5);
    lab.start();
    lab.runTo(40);
    ASSERT_EQ(lab.runner().log().stages.size(), 1u);
    StageLog& ended = lab.runner().log().stages[0];
    ended.firstRow = firstRow;
    ended.rows = rows;
    EXPECT_REFUSED(restoreRefusal(twoStages(), lab.checkpoint()),
                   "section 11 \"run log\": stage \"a\" with");
  }
}

TEST(CheckpointValues, TheStageUnderWayMustLieInTheLog) {
  LabInMemory lab(twoStages(), Material{}, tinyPack(), 5);
  lab.start();
  lab.runTo(40);
  const std::string good = lab.checkpoint();
  const Span runner = sectionsOf(good)[11];
  ASSERT_EQ(runner.name, "runner");
  // the stage, the rate factor, the steps, under way; then its log: name, first step, steps,
  // what stopped it, first row
  const std::size_t name = runner.payload() + 25, firstStep = name + 8 + u64At(good, name);
  const std::size_t stoppedBy = firstStep + 16, firstRow = stoppedBy + 8 + u64At(good, stoppedBy);
  ASSERT_EQ(u64At(good, firstStep), 30u);
  EXPECT_REFUSED(restoreRefusal(twoStages(), withU64(good, firstRow, 1000)),
                 "section 12 \"runner\": stage \"b\" under way from row 1000");
  EXPECT_REFUSED(restoreRefusal(twoStages(), withU64(good, firstStep, 41)),
                 "section 12 \"runner\": stage \"b\" under way from row");
  EXPECT_EQ(restoreRefusal(twoStages(), good), "");
}

}  // namespace
}  // namespace demcrete::test
