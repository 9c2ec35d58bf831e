// The impact test through runLabTest (docs/IMPACT.md), on small slabs: a projectile
// perforates and the energy balance closes; the same bits on 1 and 2 threads and when
// stopped and resumed; half the time step moves the residual velocity by little; a
// supported slab stops it; bad shots are refused with one line naming the key.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "protocol/impact.hpp"
#include "protocol/lab_test.hpp"
#include "setup/config_reader.hpp"
#include "setup/impact_config.hpp"
#include "setup/run_config.hpp"

namespace demcrete::test {
namespace {

namespace fs = std::filesystem;

// 800 spheres in a 60 x 20 x 60 mm slab, a 10 mm ogive projectile of 20 g at 400 m/s
const std::string slab = R"(
[pack]
n_particles = 800
box = ["60 mm", "20 mm", "60 mm"]
compacity = 0.58
seed = 3
[material]
[simulation]
record_interval = 10
[output]
snapshots = false
)";
const std::string shot = R"(
[protocol]
type = "impact"
velocity = "400 m/s"
duration = "0.3 ms"
[protocol.projectile]
nose = "ogive"
crh = 2
diameter = "10 mm"
shank_length = "20 mm"
mass = "20 g"
)";

class Impact : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("demcrete-impact-test-" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  LabTest run(const std::string& text, const std::string& name, int threads = 1,
              std::int64_t stopAt = 0, bool resume = false) {
    const RunConfig c = readRunTable(toml::parse(text), dir);
    LabTestOptions o;
    o.out = dir / name;
    o.threads = threads;
    o.plot = false;
    o.handleSignals = false;
    o.stopAtStep = stopAt;
    o.resume = resume;
    return runLabTest(c, o);
  }
  // the ConfigError's message of a run of `text`
  std::string refusal(const std::string& text) {
    try {
      run(text, "refused");
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "(accepted)";
  }
  fs::path dir;
};

TEST_F(Impact, AProjectilePerforatesTheSlabAndTheBalanceCloses) {
  const LabTest t = run(slab + shot, "a");
  const auto& i = t.summary["impact"];
  EXPECT_EQ(i["stopped_by"], "projectile exit");
  EXPECT_TRUE(i["perforated"].get<bool>());
  const double residual = i["residual_velocity"];
  EXPECT_GT(residual, 0.5 * 400);  // through, slowed
  EXPECT_LT(residual, 0.99 * 400);
  EXPECT_GT(i["penetration_depth"].get<double>(), 0.02 + 0.03);  // its whole length through
  EXPECT_GT(t.summary["broken_links"].get<std::size_t>(), 1000u);
  // the energy: the projectile's kinetic energy came in; nothing is work; no damping
  const auto& e = t.summary["energy"];
  EXPECT_NEAR(e["initial"].get<double>(), 0.5 * 0.02 * 400 * 400, 1e-9 * 1600);
  EXPECT_EQ(e["work"].get<double>(), 0.0);
  EXPECT_EQ(e["damping"].get<double>(), 0.0);
  EXPECT_EQ(t.summary["damping"]["kind"], "none");
  EXPECT_LT(e["relative_error_highest"].get<double>(), 0.01);
  // the kinetic energy the projectile lost went into the target
  EXPECT_GT(i["kinetic_energy_lost"].get<double>(), 0.1 * 1600);
  // the time step: the projectile moved max_travel (0.05) R_min a step at most
  EXPECT_LE(i["travel_per_step"].get<double>(), 0.05 * (1 + 1e-12));
  // the residual velocity's window lies wholly past the rear face (y = 0, outward -y)
  Body p = t.bodies.back();
  ASSERT_EQ(p.name, "projectile");
  const double end = t.log.rows.back().time;
  std::size_t window = 0;
  for (const MacroState& m : t.log.rows) {
    if (m.time < end - 1e-4) continue;
    p.position = m.bodies.back().position;
    EXPECT_GT(lowestAlong(p, {0, -1, 0}), 0.0) << "row at " << m.time;
    ++window;
  }
  EXPECT_EQ(window, i["residual_rows"].get<std::size_t>());
  // a duration that ends while it flies on past the rear face: still a perforation
  const double exitTime = i["exit_time"];
  EXPECT_LT(exitTime, end - 1e-4 + 1e-12);
  std::string shorter = shot;
  shorter.replace(shorter.find("0.3 ms"), 6, fmt::format("{} s", exitTime + 5e-5));
  const LabTest cutRun = run(slab + shorter, "cut");
  const auto& cut = cutRun.summary["impact"];
  EXPECT_EQ(cut["stopped_by"], "time");
  EXPECT_TRUE(cut["perforated"].get<bool>());
  // the craters: spheres gone by both faces, each counted once
  const std::size_t entry = i["entry_crater"]["spheres"], exit = i["exit_crater"]["spheres"];
  EXPECT_GT(entry, 0u);
  EXPECT_GT(exit, 0u);
  EXPECT_LE(entry + exit, 800u);
  EXPECT_GT(i["entry_crater"]["diameter"].get<double>(), 0.010);  // wider than the projectile
  // the links broke through the whole thickness
  std::size_t layers = 0;
  for (const auto& n : i["broken_links_by_depth"]["counts"]) layers += n.get<std::size_t>() > 0;
  EXPECT_EQ(layers, 10u);
}

TEST_F(Impact, TheSameBitsOnOneAndTwoThreadsAndWhenStoppedAndResumed) {
  const std::string one = run(slab + shot, "one", 1).summary["state_hash"];
  EXPECT_EQ(run(slab + shot, "two", 2).summary["state_hash"], one);
  const LabTest stopped = run(slab + shot, "split", 1, 300);
  ASSERT_TRUE(stopped.interrupted);
  const LabTest resumed = run(slab + shot, "split", 2, 0, true);
  EXPECT_EQ(resumed.summary["state_hash"], one);
  EXPECT_EQ(resumed.summary["impact"], run(slab + shot, "again", 1).summary["impact"]);
}

TEST_F(Impact, HalfTheStepChangesTheResidualVelocityByLittle) {
  const double full = run(slab + shot, "full").summary["impact"]["residual_velocity"];
  std::string half = shot;
  half.replace(half.find("duration"), 0, "max_travel = 0.025\n");
  const LabTest h = run(slab + half, "half");
  EXPECT_LT(h.summary["impact"]["travel_per_step"].get<double>(), 0.025 * (1 + 1e-12));
  const double residual = h.summary["impact"]["residual_velocity"];
  std::printf("residual velocity %.2f m/s, at half the step %.2f m/s\n", full, residual);
  EXPECT_LT(std::abs(residual - full), 0.02 * full);
}

TEST_F(Impact, TheWiderSkinChangesTheCostNotTheShot) {
  // an impact's skin is 1 R_min (setup/impact_config.hpp): the lab tests' 0.2 rebuilds the
  // list far more often, and gives nearly the same shot (the order of the sums differs, and a
  // broken link gives way to a contact at the next full rebuild)
  const LabTest wide = run(slab + shot, "wide");
  std::string narrow = slab + shot;
  narrow.replace(narrow.find("record_interval"), 0, "skin = 0.2\n");
  const LabTest n = run(narrow, "narrow");
  EXPECT_EQ(wide.summary["skin"].get<double>(), impactSkinFraction);
  EXPECT_EQ(n.summary["skin"].get<double>(), 0.2);
  const auto rebuilds = [](const LabTest& t) {
    return t.summary["contact_rebuilds"].get<double>();
  };
  std::printf("contact rebuilds: %.0f at skin 1, %.0f at 0.2\n", rebuilds(wide), rebuilds(n));
  EXPECT_LT(3 * rebuilds(wide), rebuilds(n));
  const double a = wide.summary["impact"]["residual_velocity"];
  const double b = n.summary["impact"]["residual_velocity"];
  EXPECT_NEAR(a, b, 5e-3 * b);
  EXPECT_EQ(wide.summary["steps"], n.summary["steps"]);
}

TEST_F(Impact, ASupportedSlabStopsASlowerProjectile) {
  std::string thick = slab;
  thick.replace(thick.find("800"), 3, "1600");
  thick.replace(thick.find("\"20 mm\""), 7, "\"40 mm\"");
  std::string slow = shot;
  slow.replace(slow.find("400 m/s"), 7, "100 m/s");
  slow.replace(slow.find("0.3 ms"), 6, "1.5 ms");
  slow.replace(slow.find("[protocol.projectile]"), 0,
               "stopped_time = \"0.05 ms\"\nstopped_fraction = 0.05\n");
  const std::string support = R"(
[[body]]
name = "support"
shape = "plane"
position = ["30 mm", "0 mm", "30 mm"]
normal = [0, -1, 0]
)";
  const LabTest t = run(thick + slow + support, "stopped");
  const auto& i = t.summary["impact"];
  EXPECT_EQ(i["stopped_by"], "projectile stopped");
  EXPECT_FALSE(i["perforated"].get<bool>());
  const double depth = i["penetration_depth"];
  EXPECT_GT(depth, 0.005);
  EXPECT_LT(depth, 0.04);
  // a crater by the struck face wider than the projectile, a smaller one at the rear
  EXPECT_GT(i["entry_crater"]["diameter"].get<double>(), 0.010);
  EXPECT_GT(i["entry_crater"]["volume"].get<double>(), i["exit_crater"]["volume"].get<double>());
  EXPECT_LT(t.summary["energy"]["relative_error_highest"].get<double>(), 0.01);
}

TEST_F(Impact, BadShotsAreRefusedNamingTheKey) {
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = slab + shot;
    const std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  EXPECT_NE(refusal(with("mass = \"20 g\"", "mass = 0")).find("protocol.projectile.mass = 0"),
            std::string::npos);
  EXPECT_NE(refusal(with("crh = 2", "crh = 0.3")).find("protocol.projectile.crh = 0.3"),
            std::string::npos);
  EXPECT_NE(refusal(with("\"400 m/s\"", "\"-400 m/s\"")).find("protocol.velocity"),
            std::string::npos);
  // a skin the debris outruns: the blow-up guard would stop the run (at least 0.2 for the
  // default max_travel 0.05; 0.2 itself is allowed, TheWiderSkinChangesTheCostNotTheShot)
  EXPECT_NE(refusal(with("record_interval", "skin = 0.19\nrecord_interval"))
                .find("simulation.skin = 0.19: allowed for an impact: at least 0.2"),
            std::string::npos);
  // the bound follows max_travel: 4 x 0.1 = 0.4, which itself runs
  std::string fast = with("duration", "max_travel = 0.1\nduration");
  fast.replace(fast.find("record_interval"), 0, "skin = 0.39\n");
  EXPECT_NE(refusal(fast).find("simulation.skin = 0.39: allowed for an impact: at least 0.4"),
            std::string::npos);
  fast.replace(fast.find("skin = 0.39"), std::string("skin = 0.39").size(), "skin = 0.4");
  EXPECT_EQ(refusal(fast), "(accepted)");
  // the projectile inside the target: nearly along the face, its nose dips into it
  EXPECT_NE(refusal(with("duration", "angle = 85\nstandoff = 0\nduration")).find("overlaps"),
            std::string::npos);
  EXPECT_NE(refusal(with("duration", "impact_point = [\"90 mm\", \"20 mm\", \"30 mm\"]\nduration"))
                .find("protocol.impact_point"),
            std::string::npos);
  // a stop test it cannot reach: the duration ends before it reaches the face
  EXPECT_NE(refusal(with("duration = \"0.3 ms\"", "duration = \"1 us\"\nstandoff = \"1 mm\""))
                .find("protocol.duration"),
            std::string::npos);
  EXPECT_NE(refusal(with("[protocol.projectile]", "[protocol.bullet]")).find("protocol.projectile"),
            std::string::npos);
  // scaled masses would change the waves; a [[body]] may not take the projectile's name
  EXPECT_NE(refusal(with("record_interval = 10", "record_interval = 10\ndensity_scaling = true"))
                .find("simulation.density_scaling = true"),
            std::string::npos);
  EXPECT_NE(refusal(slab + shot +
                    "[[body]]\nname = \"projectile\"\nshape = \"sphere\"\n"
                    "radius = \"1 mm\"\nposition = [\"0.5 m\", 0, 0]\n")
                .find("body.name = \"projectile\""),
            std::string::npos);
}

}  // namespace
}  // namespace demcrete::test
