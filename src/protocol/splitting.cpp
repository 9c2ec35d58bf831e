#include "protocol/splitting.hpp"

#include <cmath>
#include <numbers>

namespace demcrete {

bool loadedAcrossDiameter(const SampleShape& shape, int loadingAxis) {
  return shape.kind == ShapeKind::disc && shape.axis != loadingAxis;
}

double splittingStrength(double peakLoad, double diameter, double thickness) {
  return 2 * peakLoad / (std::numbers::pi * diameter * thickness);
}

std::optional<SplittingResults> readSplitting(const RunLog& log, const TestResults& results,
                                              const std::vector<Body>& bodies,
                                              const SampleShape& shape, int loadingAxis) {
  if (!loadedAcrossDiameter(shape, loadingAxis) || !results.loadingStage) return std::nullopt;
  const StageLog& stage = log.stages[*results.loadingStage];
  if (stage.sense <= 0 || stage.rows == 0) return std::nullopt;
  // the platens: the plane bodies the loading axis' goal drives
  std::vector<std::size_t> platens;
  for (std::size_t n = 0; n < bodies.size(); ++n)
    if (bodies[n].shape == BodyShape::plane && bodies[n].goal == BodyGoal(loadingAxis))
      platens.push_back(n);
  if (platens.empty()) return std::nullopt;
  SplittingResults s;
  std::size_t peakRow = stage.firstRow;
  for (std::size_t k = stage.firstRow; k < stage.firstRow + stage.rows; ++k) {
    const MacroState& m = log.rows[k];
    double load = 0;
    for (std::size_t n : platens) load += n < m.bodies.size() ? m.bodies[n].normalForce : 0;
    load /= double(platens.size());
    if (k == stage.firstRow || load > s.peakLoad) {
      s.peakLoad = load;
      peakRow = k;
    }
  }
  s.strength = splittingStrength(s.peakLoad, shape.diameter, shape.length);
  s.eps1AtPeak = log.rows[peakRow].strain[0];
  s.peakFound = peakRow != stage.firstRow + stage.rows - 1;
  return s;
}

double crackBandFraction(const std::vector<BrokenLink>& links, const Box& box,
                         const SampleShape& shape, int loadingAxis) {
  if (links.empty()) return 0;
  // across the band: the axis that is neither the disc's nor the loading axis
  const int across = 3 - shape.axis - loadingAxis;
  const double centre = 0.5 * (component(box.lo, across) + component(box.hi, across));
  const double halfWidth = 0.5 * crackBandWidthFraction * shape.diameter;
  std::size_t inside = 0;
  for (const BrokenLink& l : links)
    inside += std::abs(component(l.midpoint, across) - centre) <= halfWidth;
  return double(inside) / double(links.size());
}

}  // namespace demcrete
