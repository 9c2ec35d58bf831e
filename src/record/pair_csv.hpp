#pragma once
// The two-sphere driver's CSV (columns documented in README.md, "demcrete law").
#include <filesystem>
#include <vector>

#include "model/pair_path.hpp"

namespace demcrete {

void writePairCsv(const std::filesystem::path& file, const std::vector<PairSample>& samples);

}  // namespace demcrete
