#pragma once
// The laws a Material defines: built once, then evaluated per pair and step.
#include "laws/contact_law.hpp"
#include "laws/link_law.hpp"
#include "model/material.hpp"

namespace demcrete {

StiffnessCoefficients stiffnessOf(const Material& m);
LinkLaw linkLawOf(const Material& m);
ContactLaw contactLawOf(const Material& m);

}  // namespace demcrete
