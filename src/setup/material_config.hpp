#pragma once
// The [material] table: SPEC section 10 keys, units, defaults and allowed ranges.
#include <toml++/toml.h>

#include "model/material.hpp"

namespace demcrete {

// reads [material] (absent: the defaults); unknown keys and bad values are ConfigErrors
Material readMaterial(const toml::table* table);

// the table as it was resolved, for config.resolved.toml and reports
toml::table materialTable(const Material& m);

}  // namespace demcrete
