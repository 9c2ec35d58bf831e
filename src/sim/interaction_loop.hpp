#pragma once
// Evaluates a law on every pair of a list: kinematics from the particle arrays, the law on
// the pair's state, and the forces written to the pair's own result slot (no shared
// writes, so any thread count gives the same bits). Dispatch is static: one instantiation
// per law type, no virtual call per pair.
#include <algorithm>
#include <type_traits>

#include "core/parallel.hpp"
#include "laws/contact_law.hpp"
#include "laws/pair_kinematics.hpp"
#include "model/interactions.hpp"
#include "model/particles.hpp"
#include "sim/energy_ledger.hpp"

namespace demcrete {

// A contact candidate apart that carries no history: what ContactLaw and pairForces give
// it, without its velocities, spins or law. The law would advance its empty history by the
// step's increments dF = -K dU (the trial), find it apart, and let that history go: the
// history before the step, the trial less dF, is +0, so the energy let go is +0 or -0, and
// the dissipation's sums skip both; the history is left empty. The forces are 0 n + 0 and the
// torques -arm (n x 0) -+ 0, whose zeros keep their signs by computing them the same way. The same
// bits, for a few per cent of the work (tests/sim/apart_contact_test.cpp). Most candidates
// of a Verlet list with a wide skin are such pairs.
template <class State>
[[gnu::always_inline]] inline bool settleApartWithoutHistory(PairList<State>& list,
                                                             const Particles& p, std::size_t k) {
  if constexpr (!std::is_same_v<State, TangentialState>) {
    return false;
  } else {
    const TangentialState& t = list.state[k];
    const Index i = list.a[k], j = list.b[k];
    const Vec3 branch = p.position[j] - p.position[i];
    const double distance = norm(branch);  // as pairKinematics has it
    const double radiusA = p.radius[i], radiusB = p.radius[j];
    if (!(radiusA + radiusB - distance < 0) || t.normal != Vec3{} || t.shear != Vec3{} ||
        t.bending != Vec3{} || t.twisting != 0)
      return false;
    PairKinematics kin;
    kin.normal = (1.0 / distance) * branch;
    kin.distance = distance;
    kin.armA = armOfA(distance, radiusA, radiusB);
    kin.armB = distance - kin.armA;
    const PairForces f = pairForces(kin, LawResult{});
    InteractionResults& out = list.results;
    out.forceOnB[k] = f.forceOnB;
    out.torqueOnA[k] = f.torqueOnA;
    out.torqueOnB[k] = f.torqueOnB;
    out.normalForce[k] = 0.0;
    out.state[k] = LawResult{}.state;
    list.state[k] = TangentialState{};
    return true;
  }
}

// pair k of the list; returns what it dissipated
template <class Law, class State>
[[gnu::always_inline]] inline Dissipation evaluatePair(PairList<State>& list, const Law& law,
                                                       const Particles& p, double dt,
                                                       std::size_t k) {
  if constexpr (std::is_same_v<Law, ContactLaw>)
    if (settleApartWithoutHistory(list, p, k)) return {};
  const Index i = list.a[k], j = list.b[k];
  const PairKinematics kin =
      pairKinematics(p.position[i], p.velocity[i], p.spin[i], p.radius[i], p.position[j],
                     p.velocity[j], p.spin[j], p.radius[j], dt);
  const LawResult r = law(kin, list.state[k]);
  const PairForces f = pairForces(kin, r);
  InteractionResults& out = list.results;
  out.forceOnB[k] = f.forceOnB;
  out.torqueOnA[k] = f.torqueOnA;
  out.torqueOnB[k] = f.torqueOnB;
  out.normalForce[k] = r.normalForce;
  out.state[k] = r.state;
  return r.dissipated;
}

// evaluate(k) -> Dissipation for every pair k < n, on the threads; what they dissipated is
// added to `dissipated`, when given, for the pairs k where counted(k) (exact sums: the
// threads' split changes nothing)
template <class Evaluate, class Counted>
void forPairs(std::size_t n, DissipationSums* dissipated, Evaluate evaluate, Counted counted) {
#pragma omp parallel if (long(n) >= minParallelItems)
  {
    DissipationSums mine;
#pragma omp for schedule(static)
    for (long k = 0; k < long(n); ++k) {
      const Dissipation d = evaluate(std::size_t(k));
      if (counted(std::size_t(k))) mine.add(d);
    }
    if (dissipated) {
#pragma omp critical(demcrete_dissipation)
      dissipated->add(mine);
    }
  }
}

// every pair of the list; the dissipation of those whose sphere a is countedFrom or above
// (the others, across a rank's boundary, are another rank's to count: sim/domain.hpp)
template <class Law, class State>
void evaluatePairs(PairList<State>& list, const Law& law, const Particles& p, double dt,
                   DissipationSums* dissipated = nullptr, Index countedFrom = 0) {
  forPairs(
      list.size(), dissipated, [&](std::size_t k) { return evaluatePair(list, law, p, dt, k); },
      [&](std::size_t k) { return list.a[k] >= countedFrom; });
}

}  // namespace demcrete
