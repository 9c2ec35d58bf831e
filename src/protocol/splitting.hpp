#pragma once
// The splitting (Brazilian) test's results: a disc between the two flat platens, loaded
// along a diameter (docs/PROTOCOLS.md). Its splitting strength is the tensile stress that
// the elastic solution of a disc under two opposite line loads P puts across the loaded
// diameter: 2 P / (pi D t), D the diameter, t the thickness. P is the peak of the platens'
// normal force (their mean) in the loading stage; that stage stops at the first drop below
// peak_fraction of the load so far, so the peak is the top before the first major drop.
// Where the broken links lie: the share of them within a band around the loaded diameter.
#include <optional>
#include <vector>

#include "model/body.hpp"
#include "model/sample.hpp"
#include "protocol/analysis.hpp"
#include "record/broken_link_csv.hpp"

namespace demcrete {

// the band around the loaded diameter is this fraction of the diameter wide [-]
constexpr double crackBandWidthFraction = 0.1;

// a disc whose axis is across the loading axis: the platens load a diameter
bool loadedAcrossDiameter(const SampleShape& shape, int loadingAxis);

// 2 P / (pi D t) [Pa] from P [N], D [m], t [m]
double splittingStrength(double peakLoad, double diameter, double thickness);

struct SplittingResults {
  double peakLoad = 0;  // P: the platens' mean normal force at its peak [N]
  double strength = 0;  // 2 P / (pi D t) [Pa]
  double eps1AtPeak = 0;
  bool peakFound = false;  // false: the load still rose at the stage's last row
};

// from the loading stage of `results` when it compresses the disc across its diameter
// (else nullopt); `bodies` are the run's, in the order of the rows' body readings
std::optional<SplittingResults> readSplitting(const RunLog& log, const TestResults& results,
                                              const std::vector<Body>& bodies,
                                              const SampleShape& shape, int loadingAxis);

// the share of `links` whose midpoint lies within crackBandWidthFraction D / 2 of the
// loaded diameter (the plane through the disc's axis and the loading axis); 0 for none
double crackBandFraction(const std::vector<BrokenLink>& links, const Box& box,
                         const SampleShape& shape, int loadingAxis);

}  // namespace demcrete
