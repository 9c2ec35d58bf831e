#pragma once
// Units of config values: a value is a plain number in the key's unit (SI, angles in
// degrees) or a string "<number> <unit>" such as "650 MPa" or "0.1 1/s". The core never
// sees a unit.
#include <optional>
#include <string>
#include <string_view>

namespace demcrete {

// angle: material angles, read in degrees; rotation: relative rotations, read in radians
enum class Dimension {
  none,
  stress,
  length,
  angle,
  rotation,
  density,
  time,
  rate,
  force,
  stressRate,
  speed,
  mass,
  inertia
};

// the unit a bare number is read in, and the units a string may carry, for messages
std::string_view baseUnit(Dimension d);
std::string unitsOf(Dimension d);

// "650 MPa" -> 6.5e8 for Dimension::stress; nullopt when the text is not a number followed
// by a unit of that dimension
std::optional<double> parseQuantity(std::string_view text, Dimension d);

}  // namespace demcrete
