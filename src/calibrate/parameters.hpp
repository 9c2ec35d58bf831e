#pragma once
// The local parameters a calibration may set free (SPEC section 10 keys), each with the
// Material field it sets, the bounds it is searched in by default and whether it is
// searched on a log scale.
#include <string_view>

#include "model/material.hpp"
#include "setup/units.hpp"

namespace demcrete {

struct ParameterInfo {
  std::string_view key;     // the [material] key
  double Material::*field;  // what it sets
  Dimension dimension;      // how bounds are read from a config
  double lower, upper;      // default search bounds, in the key's base unit
  bool logScale;            // searched in ln(value): the parameters that span decades
};

// nullptr when `key` cannot be calibrated
const ParameterInfo* findParameter(std::string_view key);

// the Material field of a calibratable key (findParameter(key) must be non-null)
double& parameterValue(Material& m, std::string_view key);
double parameterValue(const Material& m, std::string_view key);

}  // namespace demcrete
