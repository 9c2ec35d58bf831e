#pragma once
// The history an interaction carries from step to step: what the laws read and update.
// Data only; the laws in src/laws define what the fields mean.
#include "core/vec3.hpp"

namespace demcrete {

struct LinkNormalState {
  double dEq = 0;          // D_eq: distance at creation [m]
  double dMin = 0;         // smallest distance reached [m]: eps_pm = (D_eq - dMin) / D_eq
  double dRef = 0;         // D_ref: zero-force distance of the unloading line [m]
  double unloadRatio = 1;  // K_u / Kn [-]
  double maxOpening = 0;   // largest D - D_ref reached in tension [m]
  double peakOpening = 0;  // under a rate law, the opening of the tension peak, fixed when
                           // the link passed it (0: not yet, or no rate law) [m]
  // dRef and unloadRatio are functions of dMin, cached so that an unloaded link costs
  // no exp per step.
};

struct TangentialState {
  Vec3 shear;           // Fs on b [N], tangential
  Vec3 bending;         // rolling moment on b [N m], tangential
  double twisting = 0;  // twisting moment on b about n [N m]
  Vec3 normal;          // n of the last step (zero before the first)
};

struct LinkState {
  LinkNormalState normal;
  TangentialState tangential;
  bool broken = false;
};

}  // namespace demcrete
