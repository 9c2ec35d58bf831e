#pragma once
// The [material] table: SPEC section 10 keys, units, defaults and allowed ranges.
#include <filesystem>

#include <toml++/toml.h>

#include "model/material.hpp"

namespace demcrete {

// reads [material] (absent: the defaults); unknown keys and bad values are ConfigErrors
Material readMaterial(const toml::table* table);

// [material] with `file = "path"` (relative to `configDir`) replaced by the [material]
// table of that file (a calibrated.toml), the other keys of `table` overriding it; a
// table without `file` as it is; nullptr: an empty table
toml::table expandMaterialTable(const toml::table* table, const std::filesystem::path& configDir);

// the table as it was resolved, for config.resolved.toml and reports
toml::table materialTable(const Material& m);

}  // namespace demcrete
