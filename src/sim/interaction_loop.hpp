#pragma once
// Evaluates a law on every pair of a list: kinematics from the particle arrays, the law on
// the pair's state, and the forces written to the pair's own result slot (no shared
// writes, so any thread count gives the same bits). Dispatch is static: one instantiation
// per law type, no virtual call per pair.
#include "core/parallel.hpp"
#include "laws/pair_kinematics.hpp"
#include "model/interactions.hpp"
#include "model/particles.hpp"

namespace demcrete {

// pair k of the list
template <class Law, class State>
[[gnu::always_inline]] inline void evaluatePair(PairList<State>& list, const Law& law,
                                                const Particles& p, double dt, std::size_t k) {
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
}

template <class Law, class State>
void evaluatePairs(PairList<State>& list, const Law& law, const Particles& p, double dt) {
  const long n = long(list.size());
#pragma omp parallel for schedule(static) if (n >= minParallelItems)
  for (long k = 0; k < n; ++k) evaluatePair(list, law, p, dt, std::size_t(k));
}

}  // namespace demcrete
