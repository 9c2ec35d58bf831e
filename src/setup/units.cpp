#include "setup/units.hpp"

#include <array>
#include <charconv>
#include <numbers>

namespace demcrete {

namespace {

struct Unit {
  std::string_view symbol;
  Dimension dimension;
  double factor;  // to the key's base unit
};

constexpr double degreesPerRadian = 180.0 / std::numbers::pi;

constexpr std::array units{
    Unit{"", Dimension::none, 1.0},
    Unit{"%", Dimension::none, 1e-2},
    Unit{"Pa", Dimension::stress, 1.0},
    Unit{"kPa", Dimension::stress, 1e3},
    Unit{"MPa", Dimension::stress, 1e6},
    Unit{"GPa", Dimension::stress, 1e9},
    Unit{"m", Dimension::length, 1.0},
    Unit{"cm", Dimension::length, 1e-2},
    Unit{"mm", Dimension::length, 1e-3},
    Unit{"um", Dimension::length, 1e-6},
    Unit{"nm", Dimension::length, 1e-9},
    Unit{"deg", Dimension::angle, 1.0},
    Unit{"rad", Dimension::angle, degreesPerRadian},
    Unit{"mrad", Dimension::angle, 1e-3 * degreesPerRadian},
    Unit{"rad", Dimension::rotation, 1.0},
    Unit{"mrad", Dimension::rotation, 1e-3},
    Unit{"deg", Dimension::rotation, 1.0 / degreesPerRadian},
    Unit{"kg/m^3", Dimension::density, 1.0},
    Unit{"g/cm^3", Dimension::density, 1e3},
    Unit{"s", Dimension::time, 1.0},
    Unit{"ms", Dimension::time, 1e-3},
    Unit{"us", Dimension::time, 1e-6},
    Unit{"min", Dimension::time, 60.0},
    Unit{"h", Dimension::time, 3600.0},
    Unit{"1/s", Dimension::rate, 1.0},
    Unit{"Pa/s", Dimension::stressRate, 1.0},
    Unit{"MPa/s", Dimension::stressRate, 1e6},
    Unit{"GPa/s", Dimension::stressRate, 1e9},
    Unit{"m/s", Dimension::speed, 1.0},
    Unit{"mm/s", Dimension::speed, 1e-3},
    Unit{"kg", Dimension::mass, 1.0},
    Unit{"g", Dimension::mass, 1e-3},
    Unit{"kg m^2", Dimension::inertia, 1.0},
    Unit{"g mm^2", Dimension::inertia, 1e-9},
    Unit{"N", Dimension::force, 1.0},
    Unit{"kN", Dimension::force, 1e3},
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

std::string_view baseUnit(Dimension d) {
  switch (d) {
    case Dimension::none: return "-";
    case Dimension::stress: return "Pa";
    case Dimension::length: return "m";
    case Dimension::angle: return "deg";
    case Dimension::rotation: return "rad";
    case Dimension::density: return "kg/m^3";
    case Dimension::time: return "s";
    case Dimension::rate: return "1/s";
    case Dimension::force: return "N";
    case Dimension::stressRate: return "Pa/s";
    case Dimension::speed: return "m/s";
    case Dimension::mass: return "kg";
    case Dimension::inertia: return "kg m^2";
  }
  return "?";
}

std::string unitsOf(Dimension d) {
  std::string list;
  for (const Unit& u : units) {
    if (u.dimension != d || u.symbol.empty()) continue;
    if (!list.empty()) list += ", ";
    list += u.symbol;
  }
  return list;
}

std::optional<double> parseQuantity(std::string_view text, Dimension d) {
  text = trim(text);
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc{}) return std::nullopt;
  const std::string_view symbol = trim(text.substr(static_cast<size_t>(end - text.data())));
  for (const Unit& u : units)
    if (u.dimension == d && u.symbol == symbol) return value * u.factor;
  return std::nullopt;
}

}  // namespace demcrete
