#pragma once
// The config of `demcrete law`: [material], [pair] and the [[path]] segments.
#include <string>
#include <vector>

#include "model/material.hpp"
#include "model/pair_path.hpp"

namespace demcrete {

struct LawConfig {
  Material material;
  PairSpec pair;
  std::vector<PathSegment> path;
};

LawConfig readLawConfig(const std::string& file);

}  // namespace demcrete
