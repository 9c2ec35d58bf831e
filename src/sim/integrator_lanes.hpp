#pragma once
// The leapfrog update of sim/integrator.hpp on W consecutive spheres at a time: a Vec3
// array of W spheres is 3 W consecutive doubles, updated as three Lanes<W> with each
// sphere's dt / m repeated over its three components, so every component gets the
// scalar update's operations in the same order (the same bits). A block with a sphere
// glued to a body runs integrateSphere. Compiled per instruction set, like core/lanes.hpp.
#include <cstddef>
#include <cstdint>
#include <utility>

#include "core/lanes.hpp"
#include "sim/integrator.hpp"

namespace demcrete::DEMCRETE_SIMD_NS {

// part P of the 3 W components of W spheres: lane j holds sphere (P W + j) / 3's value
template <int P, class V>
[[gnu::always_inline]] inline V perComponent(V perSphere) {
  return [&]<int... j>(std::integer_sequence<int, j...>) {
    return __builtin_shufflevector(perSphere, perSphere, ((P * widthOf<V> + j) / 3)...);
  }
  (std::make_integer_sequence<int, widthOf<V>>{});
}

// damped(): f - d |f| sign(v), sign(v) being 1, -1 or 0 (for 0 and NaN)
template <class V>
[[gnu::always_inline]] inline V dampedLanes(V f, V v, double d) {
  const V zero = broadcast<V>(0.0);
  const V sign = select(greaterThan(v, zero), broadcast<V>(1.0),
                        select(lessThan(v, zero), broadcast<V>(-1.0), zero));
  return f - d * abs(f) * sign;
}

template <int W>
void integrateRange(IntegratorChunk& c) {
  using V = Lanes<W>;
  Particles& p = c.p;
  const bool anyHeld = !p.heldBy.empty();
  std::size_t i = c.begin;
  for (; i + W <= c.end; i += W) {
    bool held = false;
    for (int l = 0; anyHeld && l < W; ++l) held = held || p.heldBy[i + std::size_t(l)] >= 0;
    if (held) {
      for (std::size_t j = i; j < i + W; ++j) integrateSphere(p, c.bodies, c.damping, c.dt, j);
      continue;
    }
    const V byMass = c.dt / loadLanes<V>(&p.mass[i]);
    const V byInertia = c.dt / loadLanes<V>(&p.inertia[i]);
    double* position = &p.position[i].x;
    double* velocity = &p.velocity[i].x;
    double* spin = &p.spin[i].x;
    const double* force = &p.force[i].x;
    const double* torque = &p.torque[i].x;
    auto part = [&]<int P>(std::integral_constant<int, P>) {
      const std::size_t o = std::size_t(P * W);
      const V v = loadLanes<V>(velocity + o) +
                  perComponent<P>(byMass) *
                      dampedLanes(loadLanes<V>(force + o), loadLanes<V>(velocity + o), c.damping);
      storeLanes(velocity + o, v);
      storeLanes(spin + o,
                 loadLanes<V>(spin + o) +
                     perComponent<P>(byInertia) *
                         dampedLanes(loadLanes<V>(torque + o), loadLanes<V>(spin + o), c.damping));
      storeLanes(position + o, loadLanes<V>(position + o) + c.dt * v);
    };
    part(std::integral_constant<int, 0>{});
    part(std::integral_constant<int, 1>{});
    part(std::integral_constant<int, 2>{});
  }
  for (; i < c.end; ++i) integrateSphere(p, c.bodies, c.damping, c.dt, i);
}

}  // namespace demcrete::DEMCRETE_SIMD_NS
