// The cylinder confined by a fluid pressure through a membrane (M1,
// model/membrane_boundary.hpp, sim/membrane_loop.hpp) on the tiny cylinder: s2 = s3 = the
// pressure by construction and, from the spheres' forces on the nodes, the Love-Weber
// lateral stress is the pressure less the membrane's own radial share; no sphere centre
// leaves the membrane at high pressure; the membrane does not shorten dt by more than 10 %;
// the same bits on one and two threads and across a checkpoint; [specimen] errors.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "boundary/specimen_geometry.hpp"
#include "checkpoint_fixture.hpp"
#include "laws/membrane_law.hpp"
#include "setup/config_reader.hpp"
#include "sim/membrane_loop.hpp"

namespace demcrete::test {
namespace {

ProtocolConfig membraneTriaxial(double confinement, double strainLimit) {
  ProtocolConfig c = protocolOf("triaxial");
  c.confinement = confinement;
  c.axial_strain_limit = strainLimit;
  return c;
}

ConfinementConfig withMembrane() {
  ConfinementConfig c;
  c.membrane = true;
  return c;
}

// the tiny cylinder's axis: y through x = z = 10 mm
double radialDistance(const Vec3& x) { return std::hypot(x.x - 0.01, x.z - 0.01); }
Vec3 radialDirection(const Vec3& x) {
  const Vec3 r{x.x - 0.01, 0, x.z - 0.01};
  return r * (1.0 / norm(r));
}

// the Love-Weber lateral stress of the spheres on the free nodes (the end rings' load goes
// to the platens) over their lateral area, and the links' outward share on them
struct LateralReading {
  double loveWeber = 0, links = 0;
};
LateralReading lateralReading(const Simulation& sim) {
  const MembraneBoundary& m = *sim.membrane;
  const double h = specimenLength(sim.bodies, 1) /
                   double(m.size() / m.membrane.endRing[0].size() - 1);  // ring spacing
  const double area =
      2 * std::numbers::pi * sim.bodies[m.body].radius * (specimenLength(sim.bodies, 1) - h);
  LateralReading r;
  for (std::size_t k = 0; k < m.contacts.size(); ++k) {
    const Index j = m.contacts.b[k];
    if (m.tiedTo[j] < 0)
      r.loveWeber += dot(m.contacts.results.forceOnB[k], radialDirection(m.position[j]));
  }
  std::vector<Vec3> links(m.size());
  addMembraneLinkForces(m.membrane, MembraneLinkLaw::forSheet(m.membrane.stiffness), m.position,
                        links);
  for (std::size_t j = 0; j < m.size(); ++j)
    if (m.tiedTo[j] < 0) r.links += dot(links[j], radialDirection(m.position[j]));
  r.loveWeber /= area;
  r.links /= area;
  return r;
}

TEST(MembraneRuns, TheLateralStressIsThePressure) {
  const ProtocolConfig c = membraneTriaxial(10e6, 2e-3);
  LabInMemory lab(c, Material{}, tinyCylinder(), 50, withMembrane(), c.confinement);
  lab.start();
  lab.runToEnd();
  const RunLog& log = lab.runner().log();
  ASSERT_EQ(log.stages.size(), 2u);
  const StageLog& dev = log.stages[1];
  EXPECT_EQ(dev.stoppedBy, "axial strain limit");
  for (std::size_t k = dev.firstRow; k < dev.firstRow + dev.rows; ++k) {
    EXPECT_EQ(log.rows[k].stress[1], log.rows[k].stress[2]) << "row " << k;
    EXPECT_NEAR(log.rows[k].stress[1], c.confinement, 1e-12 * c.confinement) << "row " << k;
  }
  EXPECT_GT(log.rows.back().q, log.rows[dev.firstRow].q + 5e6);  // the deviator rose
  const LateralReading r = lateralReading(lab.sim());
  std::printf(
      "Love-Weber %.6g Pa, links %.6g Pa, p %.6g Pa: (LW - p) / p = %.4f, (LW + links "
      "- p) / p = %.5f; lateral strain %.4f; dt %.4g s\n",
      r.loveWeber, r.links, c.confinement, r.loveWeber / c.confinement - 1,
      (r.loveWeber + r.links) / c.confinement - 1, log.rows.back().strain[1], lab.sim().timeStep());
  // the nodes in equilibrium: the spheres take the pressure less the links' outward share
  EXPECT_NEAR(r.loveWeber, c.confinement, 0.01 * c.confinement + std::abs(r.links));
  EXPECT_NEAR(r.loveWeber + r.links, c.confinement, 0.01 * c.confinement);
}

// the largest radius of the membrane's nodes near x (within two node spacings along the
// membrane), or 0 if none is
double localMembraneRadius(const MembraneBoundary& m, const Vec3& x, double spacing) {
  const double rx = radialDistance(x);
  double outer = 0;
  for (std::size_t j = 0; j < m.size(); ++j) {
    const Vec3& y = m.position[j];
    const double ry = radialDistance(y);
    const double along = std::abs(y.y - x.y);
    const double angle =
        std::acos(std::clamp(dot(radialDirection(x), radialDirection(y)), -1.0, 1.0));
    if (along <= 2 * spacing && angle * std::max(rx, ry) <= 2 * spacing)
      outer = std::max(outer, ry);
  }
  return outer;
}

TEST(MembraneRuns, NoSphereCentreLeavesTheMembraneAtHighPressure) {
  const ProtocolConfig c = membraneTriaxial(200e6, 0.02);
  LabInMemory lab(c, Material{}, tinyCylinder(), 200, withMembrane(), c.confinement);
  const MembraneBoundary& m = *lab.sim().membrane;
  const double spacing = m.membrane.edgeRestLength.front();
  lab.start();
  std::size_t checks = 0;
  double closest = INFINITY;  // the smallest (membrane radius - centre's) / sphere radius
  while (!lab.runner().done()) {
    lab.runner().advance();
    if (lab.sim().steps() % 500 != 0) continue;
    ++checks;
    const Particles& p = lab.sim().particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double local = localMembraneRadius(m, p.position[i], spacing);
      if (local == 0) continue;  // far from the membrane
      closest = std::min(closest, (local - radialDistance(p.position[i])) / p.radius[i]);
      ASSERT_LE(radialDistance(p.position[i]), local)
          << "sphere " << i << " outside the membrane at step " << lab.sim().steps();
    }
  }
  const RunLog& log = lab.runner().log();
  std::printf(
      "%.0f MPa: %zu checks over %lld steps, axial strain %.4f, lateral %.4f, closest "
      "centre %.3f R inside the membrane\n",
      c.confinement / 1e6, checks, (long long)lab.sim().steps(), log.rows.back().strain[0],
      log.rows.back().strain[1], closest);
  EXPECT_EQ(log.stages.back().stoppedBy, "axial strain limit");
  EXPECT_GT(checks, 5u);
  EXPECT_GT(closest, 0.0);
}

TEST(MembraneRuns, TheMembraneCostsTheTimeStepNoMoreThanTenPerCent) {
  const ProtocolConfig c = membraneTriaxial(10e6, 1e-3);
  LabInMemory rigid(c, Material{}, tinyCylinder(), 50);
  LabInMemory membrane(c, Material{}, tinyCylinder(), 50, withMembrane(), c.confinement);
  for (LabInMemory* lab : {&rigid, &membrane}) {
    lab->start();
    lab->runToEnd();
  }
  const Simulation& sim = membrane.sim();
  const double nodeStep = membraneNodeCriticalStep(*sim.membrane, sim.particles, sim.contactLaw());
  std::printf(
      "dt: %.5g s with the membrane, %.5g s in the rigid wall (ratio %.4f); the nodes' "
      "dt / sqrt(m / K) %.3f\n",
      sim.timeStep(), rigid.sim().timeStep(), sim.timeStep() / rigid.sim().timeStep(),
      sim.timeStep() / nodeStep);
  EXPECT_GE(sim.timeStep(), 0.9 * rigid.sim().timeStep());
  // leapfrog is stable for dt < 2 sqrt(m / K): the nodes are, by their masses
  EXPECT_LT(sim.timeStep(), 2 * nodeStep);
}

TEST(MembraneRuns, BitwiseTheSameForOneAndTwoThreads) {
  const ProtocolConfig c = membraneTriaxial(10e6, 1e-3);
  std::uint64_t hash[2];
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    LabInMemory lab(c, Material{}, tinyCylinder(), 50, withMembrane(), c.confinement);
    lab.start();
    lab.runToEnd();
    hash[threads - 1] = lab.hash();
  }
  omp_set_num_threads(1);
  EXPECT_EQ(hash[0], hash[1]);
}

// the membrane's nodes, pressure and contacts across a checkpoint, resumed on two threads
TEST(MembraneRuns, ASplitRunHasTheSameBits) {
  const ProtocolConfig c = membraneTriaxial(10e6, 1e-3);
  LabInMemory whole(c, Material{}, tinyCylinder(), 20, withMembrane(), c.confinement);
  whole.start();
  whole.runToEnd();
  const std::int64_t steps = whole.sim().steps();
  std::string bytes;
  {
    LabInMemory first(c, Material{}, tinyCylinder(), 20, withMembrane(), c.confinement);
    first.start();
    first.runTo(steps / 3);
    ASSERT_EQ(first.sim().steps(), steps / 3);
    bytes = first.checkpoint();
  }
  omp_set_num_threads(2);
  LabInMemory second(c, Material{}, tinyCylinder(), 20, withMembrane(), c.confinement);
  second.resume(bytes);
  second.runToEnd();
  omp_set_num_threads(1);
  EXPECT_EQ(second.sim().steps(), steps);
  EXPECT_EQ(second.hash(), whole.hash());
  EXPECT_TRUE(second.curve() == whole.curve());
  EXPECT_TRUE(second.checkpoint() == whole.checkpoint());
  // a checkpoint of a run without a membrane does not restore one with it
  LabInMemory rigid(c, Material{}, tinyCylinder(), 20);
  rigid.start();
  EXPECT_THROW(second.resume(rigid.checkpoint()), FormatError);
}

template <class F>
std::string configError(F f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(MembraneRuns, SpecimenTableErrorsNameTheKey) {
  auto read = [](const char* text) {
    const toml::table t = toml::parse(text);
    return readSpecimenTable(&t);
  };
  EXPECT_FALSE(read("").membrane);
  EXPECT_TRUE(read("confinement = \"membrane\"").membrane);
  EXPECT_NE(configError([&] { read("confinement = \"bag\""); }).find("specimen.confinement"),
            std::string::npos);
  EXPECT_NE(configError([&] { read("node_spacing = \"2 mm\""); }).find("specimen.node_spacing"),
            std::string::npos);
  EXPECT_NE(configError([&] {
              read("confinement = \"membrane\"\nmembrane_stiffness = -1");
            }).find("specimen.membrane_stiffness"),
            std::string::npos);
  EXPECT_NE(configError([&] {
              read("confinement = \"membrane\"\nmembrane_gap = -1");
            }).find("specimen.membrane_gap"),
            std::string::npos);
  EXPECT_NE(configError([&] { read("confinement = \"membrane\"\nsleeve = 1"); }).find("sleeve"),
            std::string::npos);
  // a box specimen has no membrane
  const Sample& box = tinyPack();
  std::vector<Body> bodies = specimenBodies(box, 0, 0, 1);
  EXPECT_NE(configError([&] {
              specimenMembrane(box, bodies, withMembrane(), 1e6, 1);
            }).find("specimen.confinement"),
            std::string::npos);
}

}  // namespace
}  // namespace demcrete::test
