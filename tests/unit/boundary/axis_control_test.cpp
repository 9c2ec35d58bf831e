// controlAxis: a loading path's goal as the controls of the two plates of its axis, the
// helper the runner and the Python module share (so that both give the same bits).
#include <gtest/gtest.h>

#include "boundary/axis_control.hpp"

namespace demcrete::test {
namespace {

using Drive = AxisGoal::Drive;
using Mode = PlateControl::Mode;

struct Box6 {
  std::vector<Plate> plates = std::vector<Plate>(6);
  std::vector<PlateControl> controls = std::vector<PlateControl>(6, {Mode::velocity, 7.0});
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
  controlAxis(b.plates, b.controls, goal(Drive::strainRate), 123.0, 1, 0.14, 0.5);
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
    controlAxis(b.plates, b.controls, goal(d), 3e6, 2, 0.07, 1.0);
    for (int n : {4, 5}) {
      EXPECT_EQ(b.controls[n].mode, Mode::stress);
      EXPECT_EQ(b.controls[n].target, 3e6);  // the target now, not the goal's final one
    }
  }
}

TEST(AxisControl, FixedStaysAndRemovedLeavesTheSample) {
  Box6 b;
  b.plates[0].active = false;
  controlAxis(b.plates, b.controls, goal(Drive::fixed), 3e6, 0, 0.07, 1.0);
  EXPECT_TRUE(b.plates[0].active && b.plates[1].active);
  EXPECT_EQ(b.controls[0].mode, Mode::fixed);
  EXPECT_EQ(b.controls[1].target, 0.0);
  controlAxis(b.plates, b.controls, goal(Drive::removed), 3e6, 0, 0.07, 1.0);
  EXPECT_FALSE(b.plates[0].active || b.plates[1].active);
  EXPECT_EQ(b.controls[0].mode, Mode::fixed);
  EXPECT_TRUE(b.plates[2].active && b.plates[5].active);
}

}  // namespace
}  // namespace demcrete::test
