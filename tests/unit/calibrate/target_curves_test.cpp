// Target curves: CSV reading, the hydrostatic RMS error and the triaxial transition, each
// against values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "../setup/config_errors.hpp"
#include "calibrate/target_curves.hpp"
#include "setup/config_reader.hpp"

namespace demcrete {
namespace {

using test::errorOf;
using test::writeConfig;

TEST(TargetCurves, ReadsACsvSkippingCommentsAndTextColumns) {
  const CurveTable t = readCurveTable(
      writeConfig("# a comment\n\nstep,stage,ev,p\n0,hydrostatic,0,0\n1,hydrostatic,0.01,2e6\n"));
  ASSERT_EQ(t.columns, (std::vector<std::string>{"step", "ev", "p"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(t.column("p")[1], 2e6);
  EXPECT_TRUE(t.has("ev"));
  EXPECT_FALSE(t.has("stage"));
}

TEST(TargetCurves, RefusesBadCsvNamingFileAndLine) {
  const std::string file = writeConfig("ev,p\n0,0\n0.1,x1\n");
  test::expectMessage(errorOf([&] { readCurveTable(file); }), file, {file, "line 3", "x1", "p"});
  const std::string ragged = writeConfig("ev,p\n0,0\n0.1\n");
  test::expectMessage(errorOf([&] { readCurveTable(ragged); }), ragged, {"line 3", "1 values"});
  const std::string empty = writeConfig("ev,p\n0,0\n");
  test::expectMessage(errorOf([&] { readCurveTable(empty); }), empty, {"at least 2 rows"});
}

TEST(TargetCurves, HydrostaticLoadingStopsAtTheTopPressure) {
  CurveTable t{{"ev", "p"}, {{0, 0}, {0.01, 10}, {0.02, 30}, {0.015, 5}}};
  const HydrostaticCurve c = hydrostaticLoading(t);
  EXPECT_EQ(c.p, (std::vector<double>{0, 10, 30}));
}

TEST(TargetCurves, RmsErrorByHand) {
  const HydrostaticCurve target{{0.0, 0.01, 0.02}, {0.0, 10.0, 20.0}};
  EXPECT_DOUBLE_EQ(hydrostaticRmsError(target, target), 0.0);
  // the model 10 % stiffer: errors 0, 1, 2 at the points; RMS sqrt(5/3) over 20
  const HydrostaticCurve stiffer{{0.0, 0.01, 0.02}, {0.0, 11.0, 22.0}};
  EXPECT_NEAR(hydrostaticRmsError(target, stiffer), std::sqrt(5.0 / 3.0) / 20.0, 1e-15);
  // interpolated between model points: the model at 0.01 is halfway, 10
  const HydrostaticCurve coarse{{0.0, 0.02}, {0.0, 20.0}};
  EXPECT_NEAR(hydrostaticRmsError(target, coarse), 0.0, 1e-15);
  // a model ending before the target's last point counts with its last pressure: 10 at
  // 0.02 gives errors 0, 0, 10
  const HydrostaticCurve shorter{{0.0, 0.01}, {0.0, 10.0}};
  EXPECT_NEAR(hydrostaticRmsError(target, shorter), std::sqrt(100.0 / 3.0) / 20.0, 1e-15);
  EXPECT_NEAR(meanPressureAt(target, stiffer), 11.0, 1e-12);
}

TEST(TargetCurves, TransitionIsTheHighestEvOfTheDeviatoricPhase) {
  // hydrostatic to 50 (rows 0-2), then deviatoric: ev = eps1 + 2 eps2 rises to 0.012
  // (row 4) and falls
  CurveTable t{{"eps1", "eps2", "s1", "confinement"},
               {{0, 0, 0, 0},
                {0.001, 0.001, 25, 25},
                {0.002, 0.002, 50, 50},
                {0.006, 0.002, 120, 49.9},
                {0.010, 0.001, 180, 50},
                {0.014, -0.002, 200, 50}}};
  const Transition tr = triaxialTransition(t);
  EXPECT_TRUE(tr.found);
  EXPECT_DOUBLE_EQ(tr.confinement, 50);
  EXPECT_DOUBLE_EQ(tr.ev, 0.012);
  EXPECT_DOUBLE_EQ(tr.eps1, 0.010);
  EXPECT_DOUBLE_EQ(tr.q, 130);
  EXPECT_DOUBLE_EQ(tr.p, (180 + 100) / 3.0);
  EXPECT_DOUBLE_EQ(tr.deviatoricStrain, 0.012);
  // still contracting at the end: not found
  t.rows.pop_back();
  EXPECT_FALSE(triaxialTransition(t).found);
  // no confinement >= 0: refused, not read past the end (found by fuzzing)
  const CurveTable pulled{{"eps1", "eps2", "s1", "confinement"}, {{0, 0, 1, -5}, {0.1, 0, 2, -6}}};
  EXPECT_THROW(triaxialTransition(pulled), ConfigError);
}

}  // namespace
}  // namespace demcrete
