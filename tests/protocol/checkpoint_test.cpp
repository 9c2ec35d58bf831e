// Split runs (docs/RELIABILITY.md): a lab test run whole against the same test stopped at a
// step, checkpointed to bytes, restored in a fresh simulation and runner (as a new process
// builds them) and run on to its end. The whole final state must be equal byte for byte (a
// checkpoint of it: every sphere, link, contact, body, counter, detection's positions, the
// runner's stage, ramps, stop-test memory, rate factor and every row of its log), and so the
// state hash and the curve. On the 300-sphere pack: a hydrostatic test, a servo triaxial with
// the rate control, a tension test that breaks links (and shortens dt twice), compaction with
// unloading (where contacts are rebuilt); splits halfway and next to the first contact
// rebuild, each time-step reduction, each stage change and the first break; written on one
// thread, resumed on two; four segments against one.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "checkpoint_fixture.hpp"

namespace demcrete::test {
namespace {

// a whole run, and the steps where its events happened (-1: none)
struct Whole {
  std::string finalState, curve;
  std::uint64_t hash = 0;
  std::int64_t steps = 0, firstRebuild = -1, firstBreak = -1;
  std::vector<std::int64_t> reductions, stageChanges;
};

Whole runWhole(const ProtocolConfig& config, const Material& m, const Sample& sample = tinyPack()) {
  LabInMemory a(config, m, sample);
  a.start();
  Whole w;
  std::size_t rebuilds = a.sim().detection().rebuilds(), reductions = 0, stages = 0;
  while (!a.runner().done()) {
    a.runner().advance();
    const std::int64_t step = a.sim().steps();
    if (a.sim().detection().rebuilds() != rebuilds && w.firstRebuild < 0) w.firstRebuild = step;
    if (a.sim().brokenLinks() > 0 && w.firstBreak < 0) w.firstBreak = step;
    if (a.sim().timeStepReductions() != reductions) w.reductions.push_back(step);
    if (a.runner().stage() != stages && !a.runner().done()) w.stageChanges.push_back(step);
    rebuilds = a.sim().detection().rebuilds();
    reductions = a.sim().timeStepReductions();
    stages = a.runner().stage();
  }
  w.finalState = a.checkpoint();
  w.curve = a.curve();
  w.hash = a.hash();
  w.steps = a.sim().steps();
  return w;
}

// the first line where two texts differ, for messages
std::string firstDifference(const std::string& a, const std::string& b) {
  std::size_t line = 1, start = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    if (a[i] != b[i]) {
      const auto end = [&](const std::string& s) {
        return s.substr(start, s.find('\n', start) - start);
      };
      return "line " + std::to_string(line) + ": " + end(a) + " | whole: " + end(b);
    }
    if (a[i] == '\n') {
      ++line;
      start = i + 1;
    }
  }
  return "one text is longer: " + std::to_string(a.size()) + " against " +
         std::to_string(b.size()) + " bytes";
}

// the run stopped at each of `splits` in turn, each segment restored from the last one's
// checkpoint bytes in a fresh object; the last one runs to the end on `threadsAfter` threads
void expectSameAsWhole(const Whole& whole, const ProtocolConfig& config, const Material& m,
                       const std::vector<std::int64_t>& splits, int threadsAfter = 1,
                       const Sample& sample = tinyPack()) {
  std::string bytes;
  for (std::size_t k = 0; k <= splits.size(); ++k) {
    if (k == splits.size()) omp_set_num_threads(threadsAfter);
    LabInMemory x(config, m, sample);
    if (k == 0)
      x.start();
    else
      x.resume(bytes);
    if (k < splits.size()) {
      x.runTo(splits[k]);
      ASSERT_EQ(x.sim().steps(), splits[k]) << "the run ended before its split";
      bytes = x.checkpoint();
      continue;
    }
    x.runToEnd();
    omp_set_num_threads(1);
    std::string where;
    for (std::int64_t s : splits) where += " " + std::to_string(s);
    EXPECT_EQ(x.sim().steps(), whole.steps) << "split at" << where;
    EXPECT_EQ(x.hash(), whole.hash) << "split at" << where;
    EXPECT_TRUE(x.curve() == whole.curve)
        << "split at" << where << ": curves differ at " << firstDifference(x.curve(), whole.curve);
    EXPECT_TRUE(x.checkpoint() == whole.finalState)
        << "split at" << where << ": the final states differ";
  }
}

// a split at each step of `at` and its two neighbours
void expectSplitsAround(const Whole& whole, const ProtocolConfig& config, const Material& m,
                        const std::vector<std::int64_t>& at) {
  for (std::int64_t s : at)
    for (std::int64_t split : {s - 1, s, s + 1})
      if (split > 0 && split < whole.steps) expectSameAsWhole(whole, config, m, {split});
}

TEST(SplitRuns, HydrostaticHalfway) {
  const Whole whole = runWhole(hydrostaticTest(), Material{});
  std::printf("hydrostatic: %lld steps\n", (long long)whole.steps);
  expectSameAsWhole(whole, hydrostaticTest(), Material{}, {whole.steps / 2});
  expectSameAsWhole(whole, hydrostaticTest(), Material{}, {1});
}

// the cylinder between its platens in its servoed wall (the radial servo's state, the
// wall's radius and the body contacts on a curved surface)
TEST(SplitRuns, TriaxialOnTheCylinderInItsWall) {
  const Whole whole = runWhole(triaxialTest(), Material{}, tinyCylinder());
  std::printf("cylinder triaxial: %lld steps\n", (long long)whole.steps);
  expectSameAsWhole(whole, triaxialTest(), Material{}, {whole.steps / 3, 2 * whole.steps / 3}, 2,
                    tinyCylinder());
}

TEST(SplitRuns, ServoTriaxialWithTheRateControlNextToTheStageChange) {
  const Whole whole = runWhole(triaxialTest(), Material{});
  std::printf("triaxial: %lld steps, stage change at %lld\n", (long long)whole.steps,
              whole.stageChanges.empty() ? -1LL : (long long)whole.stageChanges[0]);
  ASSERT_EQ(whole.stageChanges.size(), 1u);
  expectSameAsWhole(whole, triaxialTest(), Material{}, {whole.steps / 2});
  expectSplitsAround(whole, triaxialTest(), Material{}, whole.stageChanges);
}

TEST(SplitRuns, ProportionalPathWithItsFedForwardTarget) {
  const Whole whole = runWhole(proportionalTest(), Material{});
  std::printf("proportional: %lld steps\n", (long long)whole.steps);
  expectSameAsWhole(whole, proportionalTest(), Material{}, {1, 2, whole.steps / 2});
}

TEST(SplitRuns, TensionNextToTheFirstBreakAndEachTimeStepReduction) {
  const Whole whole = runWhole(tensionTest(), Material{});
  std::printf("tension: %lld steps, first break at %lld, %zu time-step reductions\n",
              (long long)whole.steps, (long long)whole.firstBreak, whole.reductions.size());
  ASSERT_GT(whole.firstBreak, 0);
  ASSERT_FALSE(whole.reductions.empty());
  expectSameAsWhole(whole, tensionTest(), Material{}, {whole.steps / 2});
  expectSplitsAround(whole, tensionTest(), Material{}, {whole.firstBreak});
  expectSplitsAround(whole, tensionTest(), Material{}, whole.reductions);
}

TEST(SplitRuns, CompactionWithUnloadingNextToTheStageChangeAndTheFirstRebuild) {
  const Whole whole = runWhole(compactionTest(), Material{});
  std::printf("compaction: %lld steps, unloading from %lld, first rebuild at %lld\n",
              (long long)whole.steps,
              whole.stageChanges.empty() ? -1LL : (long long)whole.stageChanges[0],
              (long long)whole.firstRebuild);
  ASSERT_EQ(whole.stageChanges.size(), 1u);
  ASSERT_GT(whole.firstRebuild, 0);
  expectSameAsWhole(whole, compactionTest(), Material{}, {whole.steps / 2});
  expectSplitsAround(whole, compactionTest(), Material{}, whole.stageChanges);
  expectSplitsAround(whole, compactionTest(), Material{}, {whole.firstRebuild});
}

TEST(SplitRuns, InsideAndAtTheEndOfTheSpeedRamp) {
  const Whole whole = runWhole(rampedCompressionTest(), Material{});
  // the ramp's end: 40 transits of the 40 mm box at sqrt(young / density)
  const Material m;
  const double ramp = 40 * 0.04 / std::sqrt(m.young / m.density);
  LabInMemory probe(rampedCompressionTest(), m, tinyPack());
  const auto rampSteps = std::int64_t(ramp / probe.sim().timeStep());
  std::printf("ramped compression: %lld steps, ramp over %lld\n", (long long)whole.steps,
              (long long)rampSteps);
  ASSERT_LT(rampSteps, whole.steps);
  expectSameAsWhole(whole, rampedCompressionTest(), m, {rampSteps / 3});
  expectSplitsAround(whole, rampedCompressionTest(), m, {rampSteps});
}

TEST(SplitRuns, WrittenOnOneThreadResumedOnTwo) {
  omp_set_num_threads(1);
  const Whole whole = runWhole(tensionTest(), Material{});
  expectSameAsWhole(whole, tensionTest(), Material{}, {3 * whole.steps / 4}, 2);
}

TEST(SplitRuns, FourSegmentsAgainstOne) {
  const Whole whole = runWhole(compactionTest(), Material{});
  const std::int64_t n = whole.steps;
  expectSameAsWhole(whole, compactionTest(), Material{}, {n / 4, n / 2, 3 * n / 4});
}

}  // namespace
}  // namespace demcrete::test
