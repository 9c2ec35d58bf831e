#include "calibrate/parameters.hpp"

#include <array>
#include <stdexcept>

namespace demcrete {

namespace {

// Default bounds: wide enough to hold the paper's Table 1 and the values a concrete of
// 20-60 MPa needs, narrow enough to stay where the law is meaningful (docs/CALIBRATION.md).
constexpr std::array<ParameterInfo, 13> all{{
    {"alpha", Dimension::none, 0.1, 10.0, true},
    {"beta", Dimension::none, 0.02, 1.5, true},
    {"rolling_stiffness", Dimension::none, 0.01, 10.0, true},
    {"tensile_strength", Dimension::stress, 0.2e6, 100e6, true},
    {"softening", Dimension::none, 0.5, 50.0, true},
    {"cohesion", Dimension::stress, 0.2e6, 100e6, true},
    {"friction_angle_link", Dimension::angle, 5.0, 60.0, false},
    {"friction_angle_contact", Dimension::angle, 5.0, 60.0, false},
    {"eps_max", Dimension::none, 2e-4, 2e-2, true},
    {"zeta1", Dimension::none, 0.01, 1.0, true},
    {"zeta2", Dimension::none, 1.0, 100.0, true},
    {"zeta3", Dimension::none, 0.01, 1.5, true},
    {"lambda", Dimension::none, 1.0, 20.0, true},
}};

}  // namespace

std::span<const ParameterInfo> calibratableParameters() { return all; }

const ParameterInfo* findParameter(std::string_view key) {
  for (const ParameterInfo& p : all)
    if (p.key == key) return &p;
  return nullptr;
}

std::string calibratableKeys() {
  std::string s;
  for (const ParameterInfo& p : all) s += (s.empty() ? "" : ", ") + std::string(p.key);
  return s;
}

double& parameterValue(Material& m, std::string_view key) {
  if (key == "alpha") return m.alpha;
  if (key == "beta") return m.beta;
  if (key == "rolling_stiffness") return m.rolling_stiffness;
  if (key == "tensile_strength") return m.tensile_strength;
  if (key == "softening") return m.softening;
  if (key == "cohesion") return m.cohesion;
  if (key == "friction_angle_link") return m.friction_angle_link;
  if (key == "friction_angle_contact") return m.friction_angle_contact;
  if (key == "eps_max") return m.eps_max;
  if (key == "zeta1") return m.zeta1;
  if (key == "zeta2") return m.zeta2;
  if (key == "zeta3") return m.zeta3;
  if (key == "lambda") return m.lambda;
  throw std::logic_error("parameterValue: not a calibratable key: " + std::string(key));
}

double parameterValue(const Material& m, std::string_view key) {
  return parameterValue(const_cast<Material&>(m), key);
}

}  // namespace demcrete
