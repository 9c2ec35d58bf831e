// The contact loop's shortcut for candidates apart with no history
// (sim/interaction_loop.hpp, settleApartWithoutHistory) against the whole law: on pairs in
// every direction (so that the zeros of the forces and torques take both signs), apart,
// touching, exactly at contact, with a history or one of -0 only, the shortcut must take
// exactly the pairs apart with no history, and evaluatePair must give the bits of
// pairKinematics, ContactLaw and pairForces, signed zeros included, the same state after, and
// a dissipation the exact sums cannot tell apart.
#include <bit>
#include <cstdint>

#include <gtest/gtest.h>

#include "core/random.hpp"
#include "laws/contact_law.hpp"
#include "sim/interaction_loop.hpp"

namespace demcrete {
namespace {

std::uint64_t bitsOf(double v) { return std::bit_cast<std::uint64_t>(v); }

void expectSameBits(const Vec3& got, const Vec3& want, const char* what, std::size_t k) {
  EXPECT_EQ(bitsOf(got.x), bitsOf(want.x)) << what << " x, pair " << k;
  EXPECT_EQ(bitsOf(got.y), bitsOf(want.y)) << what << " y, pair " << k;
  EXPECT_EQ(bitsOf(got.z), bitsOf(want.z)) << what << " z, pair " << k;
}

TEST(ApartContact, TheShortcutGivesTheLawsBits) {
  ContactLaw law;
  law.stiffness = {3e10 * 1.4, 0.3, 0.1};
  law.tanPhi = 0.5;
  law.rollingPlasticity = 0.1;
  Random random(7);
  Particles p;
  Contacts list;
  const double dt = 1e-7;
  constexpr std::size_t pairs = 4000;
  std::size_t apart = 0, shortcut = 0;
  for (std::size_t k = 0; k < pairs; ++k) {
    // sphere a at a random place, b in a random direction at a gap from -5 % to +20 % of
    // the radii's sum; the last eighth exactly at contact
    const double ra = random.uniform(1e-3, 2e-3), rb = random.uniform(1e-3, 2e-3);
    Vec3 direction{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)};
    direction = (1.0 / norm(direction)) * direction;
    const double gap = k % 8 == 7 ? 0.0 : random.uniform(-0.05, 0.2) * (ra + rb);
    const Vec3 a{random.uniform(0, 1), random.uniform(0, 1), random.uniform(0, 1)};
    for (const auto& [position, radius] :
         {std::pair{a, ra}, std::pair{a + (ra + rb + gap) * direction, rb}}) {
      p.position.push_back(position);
      p.radius.push_back(radius);
      p.velocity.push_back({random.uniform(-5, 5), random.uniform(-5, 5), random.uniform(-5, 5)});
      p.spin.push_back(
          {random.uniform(-1e3, 1e3), random.uniform(-1e3, 1e3), random.uniform(-1e3, 1e3)});
    }
    list.a.push_back(Index(2 * k));
    list.b.push_back(Index(2 * k + 1));
    TangentialState t;
    if (k % 5 == 4) {  // a history from an earlier touch: the whole law must take it
      t.normal = direction;
      t.shear = {1e-3, -2e-3, 0.0};
      t.shear -= dot(t.shear, direction) * direction;
      t.twisting = -1e-6;
    }
    list.state.push_back(t);
  }
  // pairs exactly at contact (overlap 0, touching for the law): a at the origin, b at
  // 0.75 = 0.5 + 0.25 along an axis; and apart pairs whose history holds only -0
  auto add = [&](Vec3 a, Vec3 b, double ra, double rb, TangentialState t) {
    for (const auto& [position, radius] : {std::pair{a, ra}, std::pair{b, rb}}) {
      p.position.push_back(position);
      p.radius.push_back(radius);
      p.velocity.push_back({1, -2, 3});
      p.spin.push_back({-40, 50, 60});
    }
    list.a.push_back(Index(p.radius.size() - 2));
    list.b.push_back(Index(p.radius.size() - 1));
    list.state.push_back(t);
  };
  TangentialState negativeZeros;
  negativeZeros.shear = {-0.0, -0.0, -0.0};
  negativeZeros.normal = {-0.0, 0.0, -0.0};
  negativeZeros.twisting = -0.0;
  for (const Vec3 axis : {Vec3{1, 0, 0}, Vec3{0, -1, 0}, Vec3{0, 0, 1}}) {
    add({0, 0, 0}, 0.75 * axis, 0.5, 0.25, {});
    add({0, 0, 0}, 0.8 * axis, 0.5, 0.25, negativeZeros);
  }
  const std::size_t all = list.a.size();
  list.results.resize(all);
  const std::vector<TangentialState> before = list.state;

  for (std::size_t k = 0; k < all; ++k) {
    const Index i = list.a[k], j = list.b[k];
    const PairKinematics kin =
        pairKinematics(p.position[i], p.velocity[i], p.spin[i], p.radius[i], p.position[j],
                       p.velocity[j], p.spin[j], p.radius[j], dt);
    TangentialState wantState = before[k];
    const LawResult want = law(kin, wantState);
    const PairForces wantForces = pairForces(kin, want);
    apart += kin.radiusA + kin.radiusB - kin.distance < 0;
    // the shortcut's own answer on a copy: it must take exactly the apart pairs without a
    // history, and evaluatePair must then give what the whole law gives
    Contacts one;
    one.a = {i};
    one.b = {j};
    one.state = {before[k]};
    one.results.resize(1);
    const bool took = settleApartWithoutHistory(one, p, 0);
    const bool empty = before[k].normal == Vec3{} && before[k].shear == Vec3{} &&
                       before[k].bending == Vec3{} && before[k].twisting == 0;
    EXPECT_EQ(took, empty && kin.radiusA + kin.radiusB - kin.distance < 0) << k;
    shortcut += took;
    if (k >= pairs) EXPECT_EQ(took, k % 2 == 1) << "exact contact or -0 history, pair " << k;

    const Dissipation got = evaluatePair(list, law, p, dt, k);
    expectSameBits(list.results.forceOnB[k], wantForces.forceOnB, "force on b", k);
    expectSameBits(list.results.torqueOnA[k], wantForces.torqueOnA, "torque on a", k);
    expectSameBits(list.results.torqueOnB[k], wantForces.torqueOnB, "torque on b", k);
    EXPECT_EQ(bitsOf(list.results.normalForce[k]), bitsOf(want.normalForce)) << k;
    EXPECT_EQ(list.results.state[k], want.state) << k;
    const TangentialState& after = list.state[k];
    expectSameBits(after.shear, wantState.shear, "shear", k);
    expectSameBits(after.bending, wantState.bending, "bending", k);
    expectSameBits(after.normal, wantState.normal, "normal", k);
    EXPECT_EQ(bitsOf(after.twisting), bitsOf(wantState.twisting)) << k;
    // the exact sums skip a zero of either sign, and adds anything else
    for (const auto& [g, w] : {std::pair{got.friction, want.dissipated.friction},
                               std::pair{got.rolling, want.dissipated.rolling},
                               std::pair{got.softening, want.dissipated.softening}}) {
      if (w == 0)
        EXPECT_EQ(g, 0.0) << k;
      else
        EXPECT_EQ(bitsOf(g), bitsOf(w)) << k;
    }
  }
  // every case was there: apart without history (the shortcut), apart with one, touching
  EXPECT_GT(shortcut, pairs / 2);
  EXPECT_GT(apart, shortcut);
  EXPECT_LT(apart, all);
}

}  // namespace
}  // namespace demcrete
