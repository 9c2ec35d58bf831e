// controlAxis: a loading path's goal as the controls of the bodies it drives (the two planes
// of its axis, a cylinder wall for a lateral axis), the helper the runner and the Python
// module share (so that both give the same bits).
#include <gtest/gtest.h>

#include "boundary/axis_control.hpp"

namespace demcrete::test {
namespace {

using Drive = AxisGoal::Drive;
using Mode = BodyControl::Mode;

// the six planes of a box (x-, x+, y-, y+, z-, z+), each driven by its axis' goal
struct Box6 {
  std::vector<Body> plates = [] {
    std::vector<Body> b(6);
    for (int n = 0; n < 6; ++n) b[n].goal = BodyGoal(boxPlaneAxis(n));
    return b;
  }();
  std::vector<BodyControl> controls = std::vector<BodyControl>(6, {Mode::velocity, 7.0});
};

AxisGoal goal(Drive drive) {
  AxisGoal g;
  g.drive = drive;
  g.strainRate = 2.0;
  g.stress = 5e6;
  g.ratio = 0.5;
  return g;
}

TEST(AxisControl, AStrainRateMovesEachPlateAtHalfTheRateOfTheLength) {
  Box6 b;
  controlAxis(b.plates, b.controls, goal(Drive::strainRate), 123.0, 1, 1, 0.14, 0.5);
  for (int n : {2, 3}) {
    EXPECT_EQ(b.controls[n].mode, Mode::velocity);
    EXPECT_EQ(b.controls[n].target, 0.5 * 2.0 * 0.5 * 0.14);  // the very double
    EXPECT_TRUE(b.plates[n].active);
  }
  for (int n : {0, 1, 4, 5}) EXPECT_EQ(b.controls[n].target, 7.0);  // other axes untouched
}

TEST(AxisControl, ServoGoalsAimAtTheTargetGiven) {
  for (Drive d : {Drive::stress, Drive::hold, Drive::ratio}) {
    Box6 b;
    controlAxis(b.plates, b.controls, goal(d), 3e6, 2, 1, 0.07, 1.0);
    for (int n : {4, 5}) {
      EXPECT_EQ(b.controls[n].mode, Mode::stress);
      EXPECT_EQ(b.controls[n].target, 3e6);  // the target now, not the goal's final one
    }
  }
}

TEST(AxisControl, FixedStaysAndRemovedLeavesTheSample) {
  Box6 b;
  b.plates[0].active = false;
  controlAxis(b.plates, b.controls, goal(Drive::fixed), 3e6, 0, 1, 0.07, 1.0);
  EXPECT_TRUE(b.plates[0].active && b.plates[1].active);
  EXPECT_EQ(b.controls[0].mode, Mode::fixed);
  EXPECT_EQ(b.controls[1].target, 0.0);
  controlAxis(b.plates, b.controls, goal(Drive::removed), 3e6, 0, 1, 0.07, 1.0);
  EXPECT_FALSE(b.plates[0].active || b.plates[1].active);
  EXPECT_EQ(b.controls[0].mode, Mode::fixed);
  EXPECT_TRUE(b.plates[2].active && b.plates[5].active);
}

// a cylinder wall with the radial goal takes both lateral goals, never the axial one; an
// undriven body none
TEST(AxisControl, AWallTakesTheLateralGoalsAndAnUndrivenBodyNone) {
  std::vector<Body> bodies(2);
  bodies[0].shape = BodyShape::cylinder;
  bodies[0].goal = BodyGoal::radial;
  std::vector<BodyControl> controls(2, {Mode::velocity, 7.0});
  controlAxis(bodies, controls, goal(Drive::strainRate), 0.0, 1, 1, 0.14, 1.0);
  EXPECT_EQ(controls[0].target, 7.0);  // the axial goal is not the wall's
  for (int axis : {0, 2}) {
    controls[0] = {Mode::fixed, 0};
    controlAxis(bodies, controls, goal(Drive::strainRate), 0.0, axis, 1, 0.07, 1.0);
    EXPECT_EQ(controls[0].mode, Mode::velocity);
    EXPECT_EQ(controls[0].target, 0.5 * 2.0 * 0.07);  // the diameter closes at the rate
  }
  EXPECT_EQ(controls[1].target, 7.0);
}

}  // namespace
}  // namespace demcrete::test
