#include "setup/config_reader.hpp"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

namespace demcrete {

Allowed positive() {
  return {[](double v) { return v > 0; }, "a finite number > 0"};
}
Allowed nonNegative() {
  return {[](double v) { return v >= 0; }, "a finite number >= 0"};
}
Allowed atLeast(double lo) {
  return {[lo](double v) { return v >= lo; }, fmt::format("a finite number >= {}", lo)};
}
Allowed halfOpen(double lo, double hi) {
  return {[lo, hi](double v) { return v >= lo && v < hi; },
          fmt::format("a number in [{}, {})", lo, hi)};
}
Allowed closed(double lo, double hi) {
  return {[lo, hi](double v) { return v >= lo && v <= hi; },
          fmt::format("a number in [{}, {}]", lo, hi)};
}
Allowed anyFinite() {
  return {[](double) { return true; }, "a finite number"};
}

std::string describe(const toml::node& node) {
  std::ostringstream out;
  if (const auto* s = node.as_string()) {
    out << '"' << s->get() << '"';
  } else if (const auto* f = node.as_floating_point()) {
    out << fmt::format("{}", f->get());
  } else {
    node.visit([&](const auto& v) { out << v; });
  }
  return out.str();
}

toml::table parseConfigFile(const std::string& path) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    throw ConfigError(fmt::format("{}:{}:{}: not valid TOML: {}", path, where.line, where.column,
                                  e.description()));
  }
}

TableReader::TableReader(const toml::table& table, std::string where)
    : table_(table), where_(std::move(where)) {}

std::string TableReader::name(std::string_view key) const {
  return where_.empty() ? std::string(key) : fmt::format("{}.{}", where_, key);
}

bool TableReader::has(std::string_view key) const { return table_.contains(key); }

double TableReader::readQuantity(std::string_view key, const toml::node& node, Dimension d,
                                 const Allowed& allowed) {
  const std::string unitText =
      d == Dimension::none
          ? std::string("a plain number")
          : fmt::format("a number in {} or a string with a unit ({})", baseUnit(d), unitsOf(d));
  double value = 0;
  if (const auto v = node.value<double>(); v && !node.is_string()) {
    value = *v;
  } else if (const auto* s = node.as_string()) {
    const auto parsed = parseQuantity(s->get(), d);
    if (!parsed)
      throw ConfigError(fmt::format("{} = {}: wrong type or unit; allowed: {}", name(key),
                                    describe(node), unitText));
    value = *parsed;
  } else {
    throw ConfigError(
        fmt::format("{} = {}: wrong type; allowed: {}", name(key), describe(node), unitText));
  }
  if (!std::isfinite(value) || !allowed.test(value))
    throw ConfigError(fmt::format("{} = {}: out of range; allowed: {}{}", name(key), describe(node),
                                  allowed.text,
                                  d == Dimension::none ? "" : fmt::format(" {}", baseUnit(d))));
  return value;
}

double TableReader::quantity(std::string_view key, Dimension d, double fallback,
                             const Allowed& allowed) {
  read_.emplace(key);
  const toml::node* node = table_.get(key);
  return node ? readQuantity(key, *node, d, allowed) : fallback;
}

double TableReader::requiredQuantity(std::string_view key, Dimension d, const Allowed& allowed) {
  read_.emplace(key);
  const toml::node* node = table_.get(key);
  if (!node)
    throw ConfigError(
        fmt::format("{} is missing; allowed: {} ({})", name(key), allowed.text, baseUnit(d)));
  return readQuantity(key, *node, d, allowed);
}

std::int64_t TableReader::positiveInteger(std::string_view key, std::int64_t fallback) {
  read_.emplace(key);
  const toml::node* node = table_.get(key);
  if (!node) return fallback;
  const auto* i = node->as_integer();
  if (!i || i->get() <= 0)
    throw ConfigError(fmt::format("{} = {}: allowed: an integer > 0", name(key), describe(*node)));
  return i->get();
}

std::int64_t TableReader::nonNegativeInteger(std::string_view key, std::int64_t fallback) {
  read_.emplace(key);
  const toml::node* node = table_.get(key);
  if (!node) return fallback;
  const auto* i = node->as_integer();
  if (!i || i->get() < 0)
    throw ConfigError(fmt::format("{} = {}: allowed: an integer >= 0", name(key), describe(*node)));
  return i->get();
}

std::int64_t TableReader::requiredPositiveInteger(std::string_view key) {
  if (!has(key))
    throw ConfigError(fmt::format("{} is missing; allowed: an integer > 0", name(key)));
  return positiveInteger(key, 0);
}

std::string TableReader::choice(std::string_view key, std::string fallback,
                                const std::vector<std::string>& options) {
  read_.emplace(key);
  const toml::node* node = table_.get(key);
  if (!node) return fallback;
  const auto* s = node->as_string();
  for (const std::string& o : options)
    if (s && s->get() == o) return o;
  std::string list;
  for (const std::string& o : options) list += (list.empty() ? "\"" : ", \"") + o + "\"";
  throw ConfigError(fmt::format("{} = {}: allowed: one of {}", name(key), describe(*node), list));
}

bool TableReader::flag(std::string_view key, bool fallback) {
  read_.emplace(key);
  const toml::node* node = table_.get(key);
  if (!node) return fallback;
  if (const auto* b = node->as_boolean()) return b->get();
  throw ConfigError(fmt::format("{} = {}: allowed: true or false", name(key), describe(*node)));
}

std::string TableReader::text(std::string_view key, std::string fallback) {
  read_.emplace(key);
  const toml::node* node = table_.get(key);
  if (!node) return fallback;
  if (const auto* s = node->as_string(); s && !s->get().empty()) return s->get();
  throw ConfigError(
      fmt::format("{} = {}: allowed: a non-empty string", name(key), describe(*node)));
}

Vec3 TableReader::vector(std::string_view key, Dimension d, Vec3 fallback) {
  read_.emplace(key);
  const toml::node* node = table_.get(key);
  if (!node) return fallback;
  const auto* a = node->as_array();
  if (!a || a->size() != 3)
    throw ConfigError(fmt::format("{} = {}: allowed: an array of 3 numbers ({})", name(key),
                                  describe(*node), baseUnit(d)));
  double c[3];
  for (size_t i = 0; i < 3; ++i)
    c[i] = readQuantity(fmt::format("{}[{}]", key, i), *a->get(i), d, anyFinite());
  return {c[0], c[1], c[2]};
}

const toml::table* TableReader::subtable(std::string_view key) {
  read_.emplace(key);
  const toml::node* node = table_.get(key);
  if (!node) return nullptr;
  if (const auto* t = node->as_table()) return t;
  throw ConfigError(fmt::format("{} = {}: allowed: a table", name(key), describe(*node)));
}

const toml::array* TableReader::array(std::string_view key) {
  read_.emplace(key);
  const toml::node* node = table_.get(key);
  if (!node) return nullptr;
  if (const auto* a = node->as_array()) return a;
  throw ConfigError(fmt::format("{} = {}: allowed: an array", name(key), describe(*node)));
}

void TableReader::allow(std::initializer_list<std::string_view> keys) {
  for (std::string_view k : keys) read_.emplace(k);
}

void TableReader::finish() const {
  for (const auto& [key, node] : table_) {
    if (read_.contains(key.str())) continue;
    std::string known;
    for (const std::string& k : read_) known += (known.empty() ? "" : ", ") + k;
    throw ConfigError(fmt::format("{} = {}: unknown key; allowed keys here: {}", name(key.str()),
                                  describe(node), known));
  }
}

}  // namespace demcrete
