// The lab tests on the experiments' specimen: a cylinder between its platens in a rigid wall
// whose radius a servo drives (M0). The wall holds the confinement while the platens load;
// s2 and s3 are the wall's one stress; ev is the cylinder's, 1 - (1 - eps1)(R / R0)^2; the
// same bits on one and two threads; a goal no body takes is refused.
#include <gtest/gtest.h>
#include <omp.h>

#include <numbers>

#include "boundary/specimen_geometry.hpp"
#include "lab_test_fixture.hpp"
#include "setup/config_reader.hpp"

namespace demcrete::test {
namespace {

ProtocolConfig cylinderTriaxial() {
  ProtocolConfig c = protocolOf("triaxial");
  c.confinement = 10e6;
  c.axial_strain_limit = 2e-3;
  return c;
}

TEST(CylinderTests, TheWallHoldsTheConfinementWhileThePlatensLoad) {
  const ProtocolConfig c = cylinderTriaxial();
  const LabRun run = runLab(c, Material{}, 50, tinyCylinder());
  ASSERT_EQ(run.log.stages.size(), 2u);
  const StageLog& dev = run.log.stages[1];
  EXPECT_EQ(dev.stoppedBy, "axial strain limit");
  ASSERT_GT(dev.rows, 10u);
  const MacroState& start = run.log.rows.front();
  // the bodies: y_lo, y_hi, wall
  ASSERT_EQ(start.bodies.size(), 3u);
  const double r0 = start.bodies[2].radius,
               h0 = start.bodies[1].position.y - start.bodies[0].position.y;
  for (std::size_t k = dev.firstRow + dev.rows / 10; k < dev.firstRow + dev.rows; ++k) {
    const MacroState& m = run.log.rows[k];
    EXPECT_EQ(m.stress[1], m.stress[2]) << "row " << k;
    EXPECT_NEAR(m.stress[1], c.confinement, 0.01 * c.confinement) << "row " << k;
    // the wall's stress is its normal force over its lateral area between the platens
    const double r = m.bodies[2].radius, h = m.bodies[1].position.y - m.bodies[0].position.y;
    EXPECT_NEAR(m.stress[1], m.bodies[2].normalForce / (2 * std::numbers::pi * r * h),
                1e-12 * c.confinement);
    EXPECT_NEAR(m.strain[1], 1 - r / r0, 1e-15) << "row " << k;
    EXPECT_NEAR(m.strain[0], 1 - h / h0, 1e-15) << "row " << k;
    EXPECT_NEAR(m.ev, 1 - (h / h0) * (r / r0) * (r / r0), 1e-12) << "row " << k;
  }
  EXPECT_GT(run.log.rows.back().q, run.log.rows[dev.firstRow].q + 5e6);  // the deviator rose
  EXPECT_GT(run.log.rows.back().strain[0], 1.9e-3);
}

TEST(CylinderTests, HydrostaticMeansTheSameStressOnThePlatensAndTheWall) {
  ProtocolConfig c = protocolOf("hydrostatic");
  c.p_max = 20e6;
  const LabRun run = runLab(c, Material{}, 50, tinyCylinder());
  ASSERT_FALSE(run.log.stages.empty());
  EXPECT_EQ(run.log.stages[0].stoppedBy, "stress reached");
  const MacroState& top = run.log.rows[run.log.stages[0].firstRow + run.log.stages[0].rows - 1];
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(top.stress[d], 20e6, 0.01 * 20e6) << d;
}

TEST(CylinderTests, BitwiseTheSameForOneAndTwoThreads) {
  ProtocolConfig c = cylinderTriaxial();
  c.axial_strain_limit = 5e-4;
  omp_set_num_threads(1);
  const LabRun one = runLab(c, Material{}, 50, tinyCylinder());
  omp_set_num_threads(2);
  const LabRun two = runLab(c, Material{}, 50, tinyCylinder());
  omp_set_num_threads(1);
  EXPECT_EQ(one.hash, two.hash);
  ASSERT_EQ(one.log.rows.size(), two.log.rows.size());
  for (std::size_t k = 0; k < one.log.rows.size(); ++k)
    EXPECT_EQ(one.log.rows[k].q, two.log.rows[k].q);
}

// x and z apart on a cylinder: one wall cannot take two goals; a lateral goal on a specimen
// with no lateral body
TEST(CylinderTests, AGoalNoBodyTakesIsRefused) {
  const Sample& sample = tinyCylinder();
  Material m;
  m.interaction_range = interactionRangeFor(sample, 12);
  Simulation sim(sample, m, SimulationSettings{});
  sim.setBodies(specimenBodies(sample, 0.0, m.platen_friction, 1), 1);
  Protocol trueTriaxial;
  Stage st;
  st.name = "x and z apart";
  st.lateral[0].drive = AxisGoal::Drive::stress;
  st.lateral[0].stress = 10e6;
  st.lateralShared = false;
  st.stop.steps = 10;
  trueTriaxial.stages = {st};
  bool refused = false;
  try {
    ProtocolRunner runner(sim, trueTriaxial, RunSettings{});
  } catch (const std::invalid_argument& e) {
    refused = true;
    EXPECT_NE(std::string(e.what()).find("x and z goals differ, but the cylinder wall takes both"),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(refused);
  // only the platens: the lateral stress goal of a triaxial test moves nothing
  std::vector<Body> platens = sim.bodies;
  platens.pop_back();
  sim.setBodies(platens, 1);
  try {
    ProtocolRunner runner(sim, buildProtocol(cylinderTriaxial()), RunSettings{});
    ADD_FAILURE() << "not refused";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("its x goal drives no body of the specimen"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace demcrete::test
