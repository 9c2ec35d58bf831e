// How quasi-static a test is (protocol/quasistatic.hpp, docs/QUASISTATIC.md): the platens'
// speed ramp as the controls see it step by step, the wave transit it is sized by, and the
// inertial number of each stage from a log made by hand.
#include <cmath>

#include <gtest/gtest.h>

#include "lab_test_fixture.hpp"
#include "protocol/quasistatic.hpp"
#include "protocol/stage_run.hpp"

namespace demcrete {
namespace {

using test::tinyPack;

TEST(SpeedRamp, ThePlatensSpeedRisesLinearlyToFullSpeedThenStays) {
  const Sample& sample = tinyPack();
  Material m;
  m.interaction_range = interactionRangeFor(sample, 12);
  Simulation sim(sample, m, SimulationSettings{});
  sim.addBoxPlates(sample.box, 0.0, m.platen_friction, 1);
  const MacroReference ref = referenceOf(sim, 0.0);
  const double rate = 2.0, dt = sim.timeStep(), ramp = 10.5 * dt;
  AxisGoal axial;
  axial.drive = AxisGoal::Drive::strainRate;
  axial.strainRate = rate;
  AxisGoal lateral;  // fixed
  const Stage stage = sharedStage("loading", axial, lateral, StopTest{});
  StageRun run(stage, readPlates(sim, ref), sim.steps(), ramp);
  const double full = 0.5 * rate * ref.length0[0];
  for (int k = 0; k < 14; ++k) {
    run.control(sim, ref, 1.0);
    // the speed of the coming step, by the time at its end
    const double expected = full * std::min(1.0, double(k + 1) * dt / ramp);
    EXPECT_NEAR(sim.bodyControls[2].target, expected, 1e-12 * full) << "step " << k;
    EXPECT_NEAR(sim.bodyControls[3].target, expected, 1e-12 * full) << "step " << k;
    EXPECT_EQ(sim.bodyControls[0].target, 0.0);  // a fixed goal does not ramp into motion
    sim.step();
  }
  // without a ramp: full speed at once
  StageRun at_once(stage, readPlates(sim, ref), sim.steps(), 0.0);
  at_once.control(sim, ref, 1.0);
  EXPECT_DOUBLE_EQ(sim.bodyControls[2].target, full);
}

TEST(SpeedRamp, AWaveTransitIsTheLengthOverTheLocalWaveSpeed) {
  Material m;
  m.young = 25e9;
  m.density = 2500;
  EXPECT_DOUBLE_EQ(waveTransitTime(m, 0.1), 0.1 / std::sqrt(1e7));  // 0.1 m at 3162 m/s
}

TEST(InertialNumber, EachStageFromItsRateItsMeanPressureAndTheSpheres) {
  RunLog log;
  auto row = [](double time, double e1, double e2, double p) {
    MacroState m;
    m.time = time;
    m.strain = {e1, e2, e2};
    m.p = p;
    return m;
  };
  // stage 1 (rows 0-2): laterals strain the fastest, 0.003 in 0.002 s, p averages 20 MPa;
  // stage 2 (rows 3-4, its start is row 2): 0.004 axially in 0.001 s, p 10 and 30 MPa
  log.rows = {row(0, 0, 0, 10e6), row(0.001, 0.001, 0.002, 20e6), row(0.002, 0.002, 0.003, 30e6),
              row(0.0025, 0.004, 0.003, 10e6), row(0.003, 0.006, 0.003, 30e6)};
  log.stages.resize(3);
  log.stages[0].firstRow = 0;
  log.stages[0].rows = 3;
  log.stages[1].firstRow = 3;
  log.stages[1].rows = 2;
  log.stages[2].firstRow = 5;  // a stage with no row of its own: no number
  const double d = 0.004, rho = 2400;
  const auto numbers = stageInertialNumbers(log, d, rho);
  ASSERT_EQ(numbers.size(), 3u);
  ASSERT_TRUE(numbers[0] && numbers[1]);
  EXPECT_DOUBLE_EQ(*numbers[0], 0.003 / 0.002 * d * std::sqrt(rho / 20e6));
  EXPECT_DOUBLE_EQ(*numbers[1], 0.004 / 0.001 * d * std::sqrt(rho / 20e6));
  EXPECT_FALSE(numbers[2]);
}

}  // namespace
}  // namespace demcrete
