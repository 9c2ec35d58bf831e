#include "calibrate/parameters.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace demcrete {

namespace {

// Default bounds: wide enough to hold the paper's Table 1 and the values a concrete of
// 20-60 MPa needs, narrow enough to stay where the law is meaningful (docs/CALIBRATION.md).
constexpr std::array<ParameterInfo, 13> all{{
    {"alpha", &Material::alpha, Dimension::none, 0.1, 10.0, true},
    {"beta", &Material::beta, Dimension::none, 0.02, 1.5, true},
    {"rolling_stiffness", &Material::rolling_stiffness, Dimension::none, 0.01, 10.0, true},
    {"tensile_strength", &Material::tensile_strength, Dimension::stress, 0.2e6, 100e6, true},
    {"softening", &Material::softening, Dimension::none, 0.5, 50.0, true},
    {"cohesion", &Material::cohesion, Dimension::stress, 0.2e6, 100e6, true},
    {"friction_angle_link", &Material::friction_angle_link, Dimension::angle, 5.0, 60.0, false},
    {"friction_angle_contact", &Material::friction_angle_contact, Dimension::angle, 5.0, 60.0,
     false},
    {"eps_max", &Material::eps_max, Dimension::none, 2e-4, 2e-2, true},
    {"zeta1", &Material::zeta1, Dimension::none, 0.01, 1.0, true},
    {"zeta2", &Material::zeta2, Dimension::none, 1.0, 100.0, true},
    {"zeta3", &Material::zeta3, Dimension::none, 0.01, 1.5, true},
    {"lambda", &Material::lambda, Dimension::none, 1.0, 20.0, true},
}};

const ParameterInfo& info(std::string_view key) {
  const ParameterInfo* p = findParameter(key);
  if (!p) throw std::logic_error("parameterValue: not a calibratable key: " + std::string(key));
  return *p;
}

}  // namespace

const ParameterInfo* findParameter(std::string_view key) {
  for (const ParameterInfo& p : all)
    if (p.key == key) return &p;
  return nullptr;
}

double& parameterValue(Material& m, std::string_view key) { return m.*info(key).field; }

double parameterValue(const Material& m, std::string_view key) { return m.*info(key).field; }

}  // namespace demcrete
