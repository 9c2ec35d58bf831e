#pragma once
// TableReader: reads one TOML table key by key, converting units and checking ranges;
// every key it was not asked for is an error (`finish`). Errors are ConfigError, whose
// one-line message names the key, the value and what is allowed.
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "core/vec3.hpp"
#include "setup/units.hpp"

namespace demcrete {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// a range check with the words that tell the user what is allowed
struct Allowed {
  std::function<bool(double)> test;
  std::string text;
};
Allowed positive();
Allowed nonNegative();
Allowed atLeast(double lo);
Allowed halfOpen(double lo, double hi);  // [lo, hi)
Allowed closed(double lo, double hi);    // [lo, hi]
Allowed anyFinite();

class TableReader {
 public:
  // `where` is the table's dotted name ("material", "path[2]") used in messages
  TableReader(const toml::table& table, std::string where);

  double quantity(std::string_view key, Dimension d, double fallback, const Allowed& allowed);
  double requiredQuantity(std::string_view key, Dimension d, const Allowed& allowed);
  std::int64_t positiveInteger(std::string_view key, std::int64_t fallback);
  std::int64_t requiredPositiveInteger(std::string_view key);
  std::int64_t nonNegativeInteger(std::string_view key, std::int64_t fallback);
  std::string choice(std::string_view key, std::string fallback,
                     const std::vector<std::string>& options);
  bool flag(std::string_view key, bool fallback);
  std::string text(std::string_view key, std::string fallback);
  Vec3 vector(std::string_view key, Dimension d, Vec3 fallback);
  bool has(std::string_view key) const;
  const toml::table* subtable(std::string_view key);
  const toml::array* array(std::string_view key);

  // keys that may be there though not read (finish() names them among the allowed ones)
  void allow(std::initializer_list<std::string_view> keys);

  // fails on the first key that was never read
  void finish() const;

  std::string name(std::string_view key) const;

 private:
  double readQuantity(std::string_view key, const toml::node& node, Dimension d,
                      const Allowed& allowed);
  const toml::table& table_;
  std::string where_;
  std::set<std::string, std::less<>> read_;
};

// "key = value" as the user wrote it, for messages
std::string describe(const toml::node& node);

// parse a TOML file; a syntax error is a ConfigError naming the file and line
toml::table parseConfigFile(const std::string& path);

}  // namespace demcrete
