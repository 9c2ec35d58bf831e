#pragma once
// The data of a two-sphere law test: the pair, its path of relative motions and the
// recorded response (see sim/pair_driver.hpp). Data only.
#include <cstdint>

#include "core/vec3.hpp"
#include "model/interaction_state.hpp"

namespace demcrete {

enum class PairKind { link, contact };

struct PairSpec {
  double radius1 = 0, radius2 = 0;  // [m]
  double distance = 0;              // initial centre distance [m] (D_eq of a link)
  PairKind kind = PairKind::link;
};

// one segment of the path: totals over the segment, applied in equal increments
struct PathSegment {
  std::int64_t steps = 1;
  double normal = 0;    // change of centre distance [m], positive = apart
  double shear = 0;     // tangential displacement of sphere 2 along t [m]
  double roll = 0;      // relative bending rotation about b [rad]
  double twist = 0;     // relative twisting rotation about n [rad]
  Vec3 rotate;          // rigid rotation of the whole pair (axis * angle) [rad]
  double duration = 0;  // the segment's time (0: none, the motion takes no time): the
                        // opening speed normal / duration a rate law reads [s]
};

struct PairSample {
  std::int64_t step = 0;
  double distance = 0;     // D [m]
  double strain = 0;       // eps = (D_eq - D)/D_eq [-] (D_eq = R1 + R2 for a contact)
  double normalForce = 0;  // Fn [N], compression positive
  double shearForce = 0;   // |Fs| [N]
  double moment = 0;       // |M| [N m]
  InteractionState state = InteractionState::none;
  double shearDisplacement = 0;  // accumulated prescribed shear [m]
  double rollAngle = 0;          // accumulated prescribed roll [rad]
  double shearAlongT = 0;        // Fs . t in the turned frame [N]
  double momentAlongB = 0;       // M . b in the turned frame [N m]
  Vec3 normal, shearVector;      // n and Fs in the global frame
};

}  // namespace demcrete
