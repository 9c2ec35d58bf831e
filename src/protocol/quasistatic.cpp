#include "protocol/quasistatic.hpp"

#include <algorithm>
#include <cmath>

namespace demcrete {

double waveTransitTime(const Material& material, double length) {
  return length / std::sqrt(material.young / material.density);
}

double speedRampOf(double transits, const Material& material, const Box& box, int loadingAxis) {
  const Vec3 size = box.size();
  const double length = loadingAxis == 0 ? size.x : (loadingAxis == 1 ? size.y : size.z);
  return transits * waveTransitTime(material, length);
}

std::vector<std::optional<double>> stageInertialNumbers(const RunLog& log, double diameter,
                                                        double density) {
  std::vector<std::optional<double>> numbers;
  for (const StageLog& s : log.stages) {
    numbers.emplace_back();
    if (s.rows == 0) continue;
    // the stage runs from the row before its first (its start) to its last
    const MacroState& from = log.rows[s.firstRow > 0 ? s.firstRow - 1 : 0];
    const MacroState& to = log.rows[s.firstRow + s.rows - 1];
    const double time = to.time - from.time;
    double sum = 0;
    for (std::size_t k = s.firstRow; k < s.firstRow + s.rows; ++k) sum += log.rows[k].p;
    const double p = std::abs(sum / double(s.rows));
    if (!(time > 0) || !(p > 0)) continue;
    double strain = 0;
    for (int d = 0; d < 3; ++d) strain = std::max(strain, std::abs(to.strain[d] - from.strain[d]));
    numbers.back() = strain / time * diameter * std::sqrt(density / p);
  }
  return numbers;
}

}  // namespace demcrete
