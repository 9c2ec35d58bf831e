#include "setup/confinement_config.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "boundary/specimen_geometry.hpp"
#include "setup/config_reader.hpp"
#include "setup/membrane_mesh.hpp"

namespace demcrete {

ConfinementConfig readSpecimenTable(const toml::table* specimen) {
  ConfinementConfig c;
  if (!specimen) return c;
  TableReader r(*specimen, "specimen");
  c.membrane = r.choice("confinement", "rigid", {"rigid", "membrane"}) == "membrane";
  for (const char* key :
       {"node_spacing", "membrane_stiffness", "membrane_gap", "membrane_friction"})
    if (!c.membrane && r.has(key))
      throw ConfigError(
          fmt::format("{}: given with specimen.confinement = \"rigid\"; allowed "
                      "with confinement = \"membrane\" only",
                      r.name(key)));
  if (r.has("node_spacing"))
    c.nodeSpacing = r.quantity("node_spacing", Dimension::length, 0, positive());
  if (r.has("membrane_stiffness"))
    c.stiffness = r.quantity("membrane_stiffness", Dimension::none, 0, positive());
  c.gap = r.quantity("membrane_gap", Dimension::length, c.gap, nonNegative());
  c.friction = r.quantity("membrane_friction", Dimension::none, c.friction, nonNegative());
  r.finish();
  return c;
}

toml::table specimenTable(const ConfinementConfig& c) {
  if (!c.membrane) return toml::table{{"confinement", "rigid"}};
  toml::table t{
      {"confinement", "membrane"}, {"membrane_gap", c.gap}, {"membrane_friction", c.friction}};
  if (c.nodeSpacing) t.insert("node_spacing", *c.nodeSpacing);
  if (c.stiffness) t.insert("membrane_stiffness", *c.stiffness);
  return t;
}

double defaultMembraneStiffness(double pressure, double spacing) {
  return std::max(pressure, membraneReferencePressureMin) * spacing / membraneBridgingStrain;
}

void checkConfinementShape(const ConfinementConfig& c, const SampleShape& shape) {
  if (c.membrane && !(shape.kind == ShapeKind::cylinder && shape.axis == 1))
    throw ConfigError(
        "specimen.confinement = \"membrane\": the [pack] is no cylinder along y; allowed: a "
        "cylinder sample along the loading axis (y), or confinement = \"rigid\"");
}

SpecimenMembrane specimenMembrane(const Sample& sample, std::vector<Body>& bodies,
                                  const ConfinementConfig& c, double pressure, int loadingAxis) {
  const int wall = radialWall(bodies);
  const PlanePair platens = planePair(bodies, loadingAxis);
  if (sample.shape.kind != ShapeKind::cylinder || sample.shape.axis != loadingAxis || wall < 0 ||
      bodies[wall].shape != BodyShape::cylinder || !platens.complete())
    throw ConfigError(
        "specimen.confinement = \"membrane\": allowed for a cylinder sample along the loading "
        "axis (y) between its platens, with its radial wall");
  SpecimenMembrane out;
  const double dMin = 2.0 * *std::min_element(sample.radius.begin(), sample.radius.end());
  out.nodeSpacing = c.nodeSpacing.value_or(defaultNodeSpacingPerDiameter * dMin);
  const double radius = 0.5 * sample.shape.diameter;
  const double stiffness =
      c.stiffness.value_or(defaultMembraneStiffness(pressure, out.nodeSpacing));
  const double lo = component(bodies[platens.lo].position, loadingAxis),
               hi = component(bodies[platens.hi].position, loadingAxis);
  Vec3 centre = 0.5 * (sample.box.lo + sample.box.hi);
  component(centre, loadingAxis) = 0.5 * (lo + hi);
  // the node radius comes with the lattice: a first one at about the right radius gives it,
  // the second puts the nodes' surfaces at the specimen's radius plus the gap
  const double nodeRadius = cylindricalMembrane(radius + 0.5 * out.nodeSpacing, hi - lo,
                                                loadingAxis, centre, out.nodeSpacing, stiffness)
                                .nodeRadius;
  out.membrane = cylindricalMembrane(radius + nodeRadius + c.gap, hi - lo, loadingAxis, centre,
                                     out.nodeSpacing, stiffness);
  Body& b = bodies[wall];
  b = Body{};
  b.name = "membrane";
  b.shape = BodyShape::membrane;
  b.goal = BodyGoal::radial;
  b.position = centre;
  b.normal = axisVector(loadingAxis);
  b.radius = radius;
  b.friction = c.friction;
  out.body = wall;
  return out;
}

}  // namespace demcrete
