#pragma once
// A sample as `demcrete pack` makes it: generated from the [pack] settings, or imported
// from an `x y z r` text (YADE's SpherePack text too) with the config's box when it gives
// one, and measured (setup/sample_measures.hpp). Front ends write and print it.
#include <string>

#include "model/sample.hpp"
#include "record/sample_report.hpp"
#include "setup/pack_config.hpp"

namespace demcrete {

struct MadeSample {
  Sample sample;
  SampleReport report;  // with its source, generation time and relaxation iterations
};

// importText "" to generate; a ConfigError when the config sets generation keys beside an
// import
MadeSample makeSample(const PackConfig& config, const std::string& importText);

}  // namespace demcrete
