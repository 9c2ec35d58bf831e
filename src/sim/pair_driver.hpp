#pragma once
// The two-sphere law driver: drives one link or contact through a prescribed path of
// relative motions in the pair's frame and records the law's response, calling the same
// law code as the time loop. The frame starts as n = x (from sphere 1 to sphere 2), shear
// direction t = y, bending axis b = z; a segment may also turn the whole pair rigidly.
#include <vector>

#include "model/material.hpp"
#include "model/pair_path.hpp"

namespace demcrete {

// one sample before the first step, then one per step
std::vector<PairSample> drivePair(const Material& material, const PairSpec& pair,
                                  const std::vector<PathSegment>& path);

}  // namespace demcrete
