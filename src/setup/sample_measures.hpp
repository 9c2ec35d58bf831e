#pragma once
// Measures a sample for its report: radii, compacity, overlaps, the compacity profile by
// depth from the wall (layers one mean diameter thick), and the links at the
// interaction range gamma that gives the requested mean number of links per sphere
// (detect/link_detection.hpp), with their fabric and orientation histogram.
#include "model/sample.hpp"
#include "record/sample_report.hpp"

namespace demcrete {

constexpr int radiusHistogramBins = 20;       // over [r_min, r_max]
constexpr int orientationHistogramBins = 10;  // over |cos theta| in [0, 1]
// the layers near the wall: the first 3 mean diameters; the bulk lies deeper
constexpr double profileWallLayers = 3;

// every field but source, generation_seconds and relaxation_iterations
SampleReport measureSample(const Sample& sample, double meanLinks);

}  // namespace demcrete
