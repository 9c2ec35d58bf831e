// The splitting test's results on a hand-made log: P is the peak of the platens' mean
// normal force in the loading stage and the strength 2 P / (pi D t); only a disc loaded
// across its diameter in compression gets one; the band fraction counts the broken links
// within D/20 of the loaded diameter.
#include <gtest/gtest.h>

#include <numbers>

#include "protocol/splitting.hpp"

namespace demcrete {
namespace {

constexpr double diameter = 0.07, thickness = 0.035;

SampleShape disc() { return {ShapeKind::disc, 2, diameter, thickness}; }

// six planes x-, x+, y-, y+, z-, z+ driven by their axis' goal
std::vector<Body> sixPlanes() {
  std::vector<Body> bodies(6);
  for (int n = 0; n < 6; ++n) {
    bodies[n].name = boxPlaneNames[n];
    bodies[n].goal = BodyGoal(boxPlaneAxis(n));
  }
  return bodies;
}

// one compression stage whose platens read `loads` (the y planes read load and 3 load,
// so their mean is 2 load), the x planes a larger force that must be ignored
RunLog logOf(const std::vector<double>& loads, double sense = 1) {
  RunLog log;
  for (std::size_t k = 0; k < loads.size(); ++k) {
    MacroState m;
    m.step = std::int64_t(k);
    m.strain[0] = 1e-4 * double(k);
    m.bodies.resize(6);
    m.bodies[0].normalForce = m.bodies[1].normalForce = 1e9;
    m.bodies[2].normalForce = loads[k];
    m.bodies[3].normalForce = 3 * loads[k];
    log.rows.push_back(m);
    log.rowStage.push_back(0);
  }
  StageLog stage;
  stage.rows = loads.size();
  stage.sense = sense;
  log.stages.push_back(stage);
  return log;
}

TestResults loadingStageZero() {
  TestResults r;
  r.loadingStage = 0;
  return r;
}

TEST(Splitting, StrengthIsTwoPOverPiDt) {
  // P = pi D t / 2 x 3 MPa gives 3 MPa
  const double p = std::numbers::pi * diameter * thickness / 2 * 3e6;
  EXPECT_DOUBLE_EQ(splittingStrength(p, diameter, thickness), 3e6);
  EXPECT_DOUBLE_EQ(splittingStrength(1000, 0.1, 0.05), 2000 / (std::numbers::pi * 0.1 * 0.05));
}

TEST(Splitting, PeakPlatenForceOfTheLoadingStage) {
  // mean platen force 2 x load: 0, 2, 10, 6, 8 kN; the peak is the third row
  const RunLog log = logOf({0, 1000, 5000, 3000, 4000});
  const auto s = readSplitting(log, loadingStageZero(), sixPlanes(), disc(), 1);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->peakLoad, 10000);
  EXPECT_EQ(s->strength, 2 * 10000 / (std::numbers::pi * diameter * thickness));
  EXPECT_EQ(s->eps1AtPeak, 2e-4);
  EXPECT_TRUE(s->peakFound);
  // still rising at the last row: no peak found
  const auto rising =
      readSplitting(logOf({0, 1000, 2000}), loadingStageZero(), sixPlanes(), disc(), 1);
  ASSERT_TRUE(rising);
  EXPECT_FALSE(rising->peakFound);
  EXPECT_EQ(rising->peakLoad, 4000);
}

TEST(Splitting, OnlyADiscCompressedAcrossItsDiameter) {
  const RunLog log = logOf({0, 1000, 500});
  const std::vector<Body> bodies = sixPlanes();
  EXPECT_FALSE(readSplitting(log, loadingStageZero(), bodies, SampleShape{}, 1));
  SampleShape alongAxis = disc();
  alongAxis.axis = 1;
  EXPECT_FALSE(readSplitting(log, loadingStageZero(), bodies, alongAxis, 1));
  const SampleShape cylinder{ShapeKind::cylinder, 2, diameter, thickness};
  EXPECT_FALSE(readSplitting(log, loadingStageZero(), bodies, cylinder, 1));
  EXPECT_FALSE(readSplitting(logOf({0, 1000, 500}, -1), loadingStageZero(), bodies, disc(), 1));
  EXPECT_FALSE(readSplitting(log, TestResults{}, bodies, disc(), 1));
  EXPECT_TRUE(readSplitting(log, loadingStageZero(), bodies, disc(), 1));
}

TEST(Splitting, BandFractionAroundTheLoadedDiameter) {
  const Box box{{0, 0, 0}, {diameter, diameter, thickness}};
  // the band: |x - 35 mm| <= 3.5 mm, whatever y and z
  std::vector<BrokenLink> links;
  for (double x : {0.035, 0.0316, 0.0384, 0.031, 0.02})
    links.push_back({0, 0, 1, Vec3{x, 0.01, 0.03}});
  EXPECT_DOUBLE_EQ(crackBandFraction(links, box, disc(), 1), 3.0 / 5.0);
  EXPECT_EQ(crackBandFraction({}, box, disc(), 1), 0);
}

}  // namespace
}  // namespace demcrete
