// What the stages run and how they score: the protocols follow the targets, the elastic
// stage is elastic, and the errors and objective are the ones worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "../setup/config_errors.hpp"
#include "calibrate/calibration_stages.hpp"

namespace demcrete {
namespace {

using test::writeConfig;

TEST(CalibrationStages, ProtocolsFollowTheTargets) {
  CalibrationConfig c;
  EXPECT_DOUBLE_EQ(*testProtocol("hydrostatic", c)["p_max"].value<double>(), 650e6);
  c.targets.hydrostatic = {{0, 0.01}, {0, 400e6}};
  EXPECT_DOUBLE_EQ(*testProtocol("hydrostatic", c)["p_max"].value<double>(), 1.1 * 400e6);
  Transition t;
  t.confinement = 50e6;
  t.deviatoricStrain = 0.025;
  c.targets.transition = t;
  const toml::table tri = testProtocol("triaxial", c);
  EXPECT_DOUBLE_EQ(*tri["confinement"].value<double>(), 50e6);
  EXPECT_DOUBLE_EQ(*tri["axial_strain_limit"].value<double>(), 1.5 * 0.025);  // past its end
  c.testOverrides["triaxial"] = toml::table{{"strain_rate", 0.5}};
  EXPECT_DOUBLE_EQ(*testProtocol("triaxial", c)["strain_rate"].value<double>(), 0.5);
  EXPECT_EQ(*testProtocol("elastic", c)["type"].value<std::string>(), "uniaxial-compression");
}

TEST(CalibrationStages, TheFirstElasticStageIsElastic) {
  Material m;
  const Material e = stageMaterial(StageKind::elastic, m, 1);
  EXPECT_GT(e.tensile_strength, 1e12);
  EXPECT_GT(e.cohesion, 1e12);
  EXPECT_DOUBLE_EQ(e.alpha, m.alpha);
  EXPECT_DOUBLE_EQ(stageMaterial(StageKind::elastic, m, 2).cohesion, m.cohesion);
  EXPECT_DOUBLE_EQ(stageMaterial(StageKind::strength, m, 1).cohesion, m.cohesion);
}

TestOutcome outcome(nlohmann::json summary, std::string curve = "") {
  TestOutcome o;
  o.ok = true;
  o.summary = std::move(summary);
  o.curveFile = std::move(curve);
  return o;
}

TEST(CalibrationStages, ElasticScoreByHand) {
  Targets t;
  t.young = 25e9;
  t.poisson = 0.2;
  const Score s =
      scoreStage(StageKind::elastic, t,
                 {{"elastic", outcome({{"young", 26e9}, {"poisson", 0.19}})}}, 0.005, 0.01);
  ASSERT_EQ(s.names, (std::vector<std::string>{"young", "poisson"}));
  EXPECT_NEAR(s.errors[0], 0.04, 1e-12);
  EXPECT_NEAR(s.errors[1], -0.05, 1e-12);
  // the residuals are ln(value / target)
  EXPECT_NEAR(s.objective, std::pow(std::log(1.04), 2) + std::pow(std::log(0.95), 2), 1e-12);
  EXPECT_FALSE(s.met);
  const Score close =
      scoreStage(StageKind::elastic, t,
                 {{"elastic", outcome({{"young", 25.1e9}, {"poisson", 0.2009}})}}, 0.005, 0.01);
  EXPECT_TRUE(close.met);
  // only E given: nu is read but not matched
  t.poisson.reset();
  const Score eOnly =
      scoreStage(StageKind::elastic, t,
                 {{"elastic", outcome({{"young", 26e9}, {"poisson", 0.19}})}}, 0.005, 0.01);
  EXPECT_NEAR(eOnly.objective, std::pow(std::log(1.04), 2), 1e-12);
}

TEST(CalibrationStages, AFailedTestScoresFarAway) {
  Targets t;
  t.sigma_t = 3e6;
  t.sigma_c = 30e6;
  TestOutcome failed;
  failed.error = "max_steps";
  const Score s =
      scoreStage(StageKind::strength, t,
                 {{"tension", failed}, {"compression", outcome({{"sigma_c", 30e6}})}}, 0.005, 0.01);
  EXPECT_TRUE(s.failed);
  EXPECT_FALSE(s.met);
  // both residuals at failedResidual: the failed test's and, as it cannot be told apart,
  // the finished one's
  EXPECT_NEAR(s.objective, 2 * failedResidual * failedResidual, 1e-9);
}

TEST(CalibrationStages, CompactionScoresTheCurve) {
  Targets t;
  t.hydrostatic = {{0.0, 0.01, 0.02}, {0.0, 10e6, 20e6}};
  const std::string model =
      writeConfig("step,stage,ev,p\n0,hydrostatic,0,0\n1,hydrostatic,0.02,22e6\n");
  const Score s =
      scoreStage(StageKind::compaction, t, {{"hydrostatic", outcome({}, model)}}, 0.005, 0.03);
  ASSERT_EQ(s.names[0], "hydrostatic_rms");
  // errors 0, 1, 2 MPa at the points: RMS sqrt(5/3) MPa over 20 MPa
  EXPECT_NEAR(s.errors[0], std::sqrt(5.0 / 3.0) / 20.0, 1e-12);
  EXPECT_FALSE(s.met);  // 6.45 % against a 3 % curve tolerance
  EXPECT_TRUE(
      scoreStage(StageKind::compaction, t, {{"hydrostatic", outcome({}, model)}}, 0.005, 0.07).met);
  EXPECT_NEAR(s.objective, s.errors[0] * s.errors[0], 1e-15);
}

TEST(CalibrationStages, LambdaReadsTheTransitionOffTheRunsCurve) {
  // a run's curve.csv: hydrostatic to 50 MPa, then deviatoric; ev = eps1 + eps2 + eps3
  // is highest at the 4th row (0.0125), q there 190 - 50
  const std::string curve = writeConfig(
      "step,stage,eps1,eps2,eps3,s1,s2,s3\n"
      "0,hydrostatic,0,0,0,0,0,0\n"
      "1,hydrostatic,0.002,0.002,0.002,50e6,50e6,50e6\n"
      "2,deviatoric,0.006,0.0015,0.0025,120e6,49e6,51e6\n"
      "3,deviatoric,0.010,0.001,0.0015,190e6,50e6,50e6\n"
      "4,deviatoric,0.014,-0.002,-0.002,200e6,50e6,50e6\n");
  const Transition tr = runTransition(curve);
  EXPECT_TRUE(tr.found);
  EXPECT_DOUBLE_EQ(tr.q, 140e6);
  EXPECT_DOUBLE_EQ(tr.eps1, 0.010);
  Targets t;
  Transition target;
  target.q = 140e6 / 1.1;
  target.p = 100e6;
  target.eps1 = 0.01;
  t.transition = target;
  const Score s = scoreStage(StageKind::lambda, t, {{"triaxial", outcome({}, curve)}}, 0.005, 0.01);
  ASSERT_EQ(s.names[0], "transition_q");
  EXPECT_NEAR(s.errors[0], 0.1, 1e-12);
  EXPECT_NEAR(s.objective, std::pow(std::log(1.1), 2), 1e-12);  // p and eps1 are read only
  EXPECT_FALSE(s.met);
  // within the tolerance but not found (the run still contracting at its end): not met
  const std::string rising = writeConfig(
      "step,stage,eps1,eps2,eps3,s1,s2,s3\n"
      "0,hydrostatic,0,0,0,0,0,0\n"
      "1,hydrostatic,0.002,0.002,0.002,50e6,50e6,50e6\n"
      "2,deviatoric,0.010,0.001,0.0015,190e6,50e6,50e6\n");
  Targets close = t;
  close.transition->q = 140e6;
  EXPECT_FALSE(
      scoreStage(StageKind::lambda, close, {{"triaxial", outcome({}, rising)}}, 0.005, 0.01).met);
  EXPECT_TRUE(
      scoreStage(StageKind::lambda, close, {{"triaxial", outcome({}, curve)}}, 0.005, 0.01).met);
  // the verification: q matched at the check tolerance, p and eps1 reported but never met
  const Achieved a = achievedValues(t, {{"triaxial", outcome({}, curve)}}, 0.02, 0.03);
  EXPECT_NEAR(a.errors.at("transition_q"), 0.1, 1e-12);
  EXPECT_FALSE(a.met.at("transition_q"));
  EXPECT_TRUE(a.values.contains("transition_p"));
  EXPECT_FALSE(a.met.contains("transition_p"));
}

TEST(CalibrationStages, AValueOfTheWrongSignStaysFinite) {
  Targets t;
  t.poisson = 0.2;
  const Score s =
      scoreStage(StageKind::elastic, t,
                 {{"elastic", outcome({{"young", 20e9}, {"poisson", -0.05}})}}, 0.005, 0.01);
  ASSERT_EQ(s.residuals.size(), 1u);
  EXPECT_TRUE(std::isfinite(s.residuals[0]));
  EXPECT_NEAR(s.residuals[0], std::log(1e-3), 1e-12);
}

}  // namespace
}  // namespace demcrete
