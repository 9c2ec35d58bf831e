#include "setup/impact_config.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <fmt/format.h>

#include "setup/config_reader.hpp"
#include "setup/mesh_solid.hpp"
#include "setup/stl_file.hpp"

namespace demcrete {

namespace {

const std::vector<std::string> noses = {"ogive", "hemispherical", "flat", "stl"};
const std::vector<std::string> freedoms = {"axial", "all"};
const std::vector<std::string> faces = {"x_lo", "x_hi", "y_lo", "y_hi", "z_lo", "z_hi"};

// the largest product of inertia with an STL projectile's axis, over the trace, that still
// counts it a principal axis [-] (a body of revolution faceted by a CAD exporter has ~1e-15)
constexpr double principalAxisTolerance = 1e-6;

// the shot tilts toward this axis from a face normal to `axis`
int tiltAxis(int axis) { return axis == 0 ? 1 : 0; }

// Simpson's rule over [lo, hi] in `intervals` (even) intervals
template <class F>
double simpson(F f, double lo, double hi, int intervals) {
  const double h = (hi - lo) / intervals;
  double sum = f(lo) + f(hi);
  for (int i = 1; i < intervals; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * f(lo + i * h);
  return sum * h / 3.0;
}

// the nose's quadrature: fine enough that the volume is exact to 1e-9 of itself
constexpr int noseIntervals = 2048;

// the rotation that turns the unit vector `from` onto the unit vector `to`
Quaternion turnOnto(const Vec3& from, const Vec3& to) {
  const Vec3 turn = cross(from, to);
  const double sine = norm(turn), angle = std::atan2(sine, dot(from, to));
  return rotationQuaternion(sine > 0 ? turn * (angle / sine)
                                     : (angle > 0 ? anyPerpendicular(from) * angle : Vec3{}));
}

// the STL projectile's keys of [protocol.projectile]: its mesh, read, scaled and checked
void readProjectileMesh(TableReader& p, const std::filesystem::path& configDir, ImpactConfig& c) {
  const std::string file = p.text("file", "");
  if (file.empty())
    throw ConfigError(fmt::format(
        "{} is missing; allowed: an STL file (ASCII or binary, a closed surface) with nose = "
        "\"stl\"",
        p.name("file")));
  c.scale = p.quantity("scale", Dimension::none, c.scale, positive());
  const Vec3 axis = p.vector("axis", Dimension::none, c.axis);
  if (!(norm(axis) > 0))
    throw ConfigError(fmt::format("{} = [{}, {}, {}]: allowed: a nonzero direction", p.name("axis"),
                                  axis.x, axis.y, axis.z));
  c.axis = axis;  // as given, so that the resolved config reads back to the same bits
  c.file = std::filesystem::absolute(configDir / file).lexically_normal().string();
  c.mesh.mesh = readStl(c.file, p.name("file"), c.scale);
  requireClosed(c.mesh.mesh, p.name("file"), c.file);
  const double volume = meshSolid(c.mesh.mesh).volume;
  if (!(std::abs(volume) > 0))
    throw ConfigError(fmt::format("{} = \"{}\": its surface encloses no volume; allowed: a solid",
                                  p.name("file"), c.file));
}

}  // namespace

ImpactConfig readImpact(TableReader& r, const std::filesystem::path& configDir) {
  ImpactConfig c;
  c.velocity = r.requiredQuantity(
      "velocity", Dimension::speed,
      {[](double v) { return v > 0; }, "a striking speed > 0 (toward the target)"});
  c.face = r.choice("face", c.face, faces);
  if (r.has("impact_point")) c.impact_point = r.vector("impact_point", Dimension::length, {});
  c.angle = r.quantity("angle", Dimension::angle, c.angle, halfOpen(0, 90));
  c.yaw = r.quantity("yaw", Dimension::angle, c.yaw, halfOpen(0, 90));
  if (c.angle + c.yaw >= 90)
    throw ConfigError(fmt::format(
        "protocol.angle + protocol.yaw = {} + {} deg: the projectile's axis would not point into "
        "the face; allowed: a sum under 90 deg",
        c.angle, c.yaw));
  if (r.has("standoff")) c.standoff = r.quantity("standoff", Dimension::length, 0, nonNegative());
  c.duration = r.requiredQuantity("duration", Dimension::time, positive());
  c.damping = r.quantity("damping", Dimension::none, c.damping, halfOpen(0, 1));
  c.residual_window = r.quantity("residual_window", Dimension::time, c.residual_window, positive());
  c.stopped_fraction =
      r.quantity("stopped_fraction", Dimension::none, c.stopped_fraction, halfOpen(1e-6, 1));
  c.stopped_time = r.quantity("stopped_time", Dimension::time, c.stopped_time, positive());
  c.max_travel = r.quantity("max_travel", Dimension::none, c.max_travel, closed(1e-4, 0.1));

  const toml::table* table = r.subtable("projectile");
  if (!table)
    throw ConfigError(
        "protocol.projectile is missing; allowed: a [protocol.projectile] table with nose, "
        "diameter, shank_length, crh (an ogive's) and mass, or nose = \"stl\", file and mass");
  TableReader p(*table, "protocol.projectile");
  c.nose = p.choice("nose", c.nose, noses);
  if (c.nose == "stl") {
    readProjectileMesh(p, configDir, c);
  } else {
    c.diameter = p.requiredQuantity("diameter", Dimension::length, positive());
    c.shank_length = p.requiredQuantity("shank_length", Dimension::length, positive());
  }
  if (c.nose == "ogive")
    c.crh = p.requiredQuantity(
        "crh", Dimension::none,
        {[](double v) { return v >= 0.5; },
         "a calibre-radius-head >= 0.5 (0.5 is a hemisphere; nose = \"flat\" for none)"});
  else if (c.nose == "hemispherical")
    c.crh = 0.5;
  c.mass = p.requiredQuantity("mass", Dimension::mass, positive());
  c.freedom = p.choice("freedom", c.freedom, freedoms);
  c.friction = p.quantity("friction", Dimension::none, c.friction, nonNegative());
  if (p.has("axial_inertia"))
    c.axial_inertia = p.quantity("axial_inertia", Dimension::inertia, 0, positive());
  if (p.has("transverse_inertia"))
    c.transverse_inertia = p.quantity("transverse_inertia", Dimension::inertia, 0, positive());
  p.finish();
  // the body turns as one symmetric about its axis: with six degrees of freedom the axis
  // must be a principal one of the mesh (products of inertia with it nil to 1e-6 of the trace)
  if (c.nose == "stl" && c.freedom == "all") {
    const SecondMoments m = meshSolid(projectileMesh(c)).moment;
    const double trace = m.xx + m.yy + m.zz;
    if (std::abs(m.xy) > principalAxisTolerance * trace ||
        std::abs(m.yz) > principalAxisTolerance * trace)
      throw ConfigError(fmt::format(
          "protocol.projectile.axis = [{}, {}, {}]: not a principal axis of the mesh's inertia "
          "(products {:.3g} and {:.3g} of its trace); allowed: a principal axis with freedom = "
          "\"all\" (the body turns as one symmetric about its axis)",
          c.axis.x, c.axis.y, c.axis.z, m.xy / trace, m.yz / trace));
  }
  // a yawed projectile's velocity is off its axis: it cannot move along its axis only
  if (c.yaw > 0 && c.freedom == "axial")
    throw ConfigError(fmt::format(
        "protocol.yaw = {} deg: a yawed projectile flies off its axis, which "
        "protocol.projectile.freedom = \"axial\" forbids; allowed: yaw = 0, or freedom = \"all\"",
        c.yaw));
  return c;
}

void insertImpact(toml::table& t, const ImpactConfig& c) {
  t.insert("velocity", c.velocity);
  t.insert("face", c.face);
  if (c.impact_point)
    t.insert("impact_point", toml::array{c.impact_point->x, c.impact_point->y, c.impact_point->z});
  t.insert("angle", c.angle);
  t.insert("yaw", c.yaw);
  if (c.standoff) t.insert("standoff", *c.standoff);
  t.insert("duration", c.duration);
  t.insert("damping", c.damping);
  t.insert("residual_window", c.residual_window);
  t.insert("stopped_fraction", c.stopped_fraction);
  t.insert("stopped_time", c.stopped_time);
  t.insert("max_travel", c.max_travel);
  toml::table p{
      {"nose", c.nose}, {"mass", c.mass}, {"freedom", c.freedom}, {"friction", c.friction}};
  if (c.nose == "stl") {
    p.insert("file", c.file);
    p.insert("scale", c.scale);
    p.insert("axis", toml::array{c.axis.x, c.axis.y, c.axis.z});
  } else {
    p.insert("diameter", c.diameter);
    p.insert("shank_length", c.shank_length);
  }
  if (c.nose == "ogive") p.insert("crh", c.crh);
  if (c.axial_inertia) p.insert("axial_inertia", *c.axial_inertia);
  if (c.transverse_inertia) p.insert("transverse_inertia", *c.transverse_inertia);
  t.insert("projectile", p);
}

ProjectileMass projectileMass(const ProjectileNose& nose, double a, double shank) {
  const double pi = std::numbers::pi, l = nose.length, back = l + shank;
  auto f = [&](double u) { return projectileSection(nose, a, shank, u); };
  // the integrals of pi f^2 u^k (k = 0, 1, 2) and of f^4
  double v = pi * a * a * shank, s1 = pi * a * a * (back * back - l * l) / 2,
         s2 = pi * a * a * (back * back * back - l * l * l) / 3, f4 = a * a * a * a * shank;
  if (l > 0) {
    v += simpson([&](double u) { return pi * f(u) * f(u); }, 0, l, noseIntervals);
    s1 += simpson([&](double u) { return pi * f(u) * f(u) * u; }, 0, l, noseIntervals);
    s2 += simpson([&](double u) { return pi * f(u) * f(u) * u * u; }, 0, l, noseIntervals);
    f4 += simpson([&](double u) { return std::pow(f(u), 4); }, 0, l, noseIntervals);
  }
  ProjectileMass m;
  m.volume = v;
  m.tipDistance = s1 / v;
  const double uc = m.tipDistance;
  // a disc of radius f: (1/2) m f^2 about its axis, (1/4) m f^2 across; then parallel axes
  m.axial = 0.5 * pi * f4 / v;
  m.transverse = (0.25 * pi * f4 + s2 - 2 * uc * s1 + uc * uc * v) / v;
  return m;
}

TriangleMesh projectileMesh(const ImpactConfig& c) {
  if (c.nose != "stl") return {};
  TriangleMesh m = c.mesh.mesh;
  const MeshSolid s = meshSolid(m);
  if (s.volume < 0)  // wound inward: turned outward
    for (auto& t : m.triangle) std::swap(t[1], t[2]);
  // the frame: the centre of mass at the origin, the axis along +y
  const auto rows = rotationRows(turnOnto(c.axis * (1.0 / norm(c.axis)), {0, 1, 0}));
  for (Vec3& v : m.vertex) {
    const Vec3 d = v - s.centroid;
    v = {dot(rows[0], d), dot(rows[1], d), dot(rows[2], d)};
  }
  return m;
}

namespace {

Body meshProjectileBody(const ImpactConfig& c) {
  Body b;
  b.name = "projectile";
  b.shape = BodyShape::mesh;
  b.goal = BodyGoal::none;
  const TriangleMesh m = projectileMesh(c);
  const MeshSolid s = meshSolid(m);
  double tip = m.vertex.front().y;
  for (const Vec3& v : m.vertex) tip = std::max(tip, v.y);
  b.nose.tipDistance = tip;
  b.normal = {0, 1, 0};
  b.friction = c.friction;
  b.freedom = c.freedom == "all" ? BodyFreedom::all : BodyFreedom::axial;
  b.mass = c.mass;
  // per unit mass: the moments per unit density over the volume
  const double across =
      0.5 * (inertiaAbout(s.moment, {1, 0, 0}) + inertiaAbout(s.moment, {0, 0, 1}));
  b.axialInertia = c.axial_inertia.value_or(c.mass * inertiaAbout(s.moment, {0, 1, 0}) / s.volume);
  b.transverseInertia = c.transverse_inertia.value_or(c.mass * across / s.volume);
  return b;
}

}  // namespace

Body projectileBody(const ImpactConfig& c) {
  if (c.nose == "stl") return meshProjectileBody(c);
  Body b;
  b.name = "projectile";
  b.shape = BodyShape::projectile;
  b.goal = BodyGoal::none;
  b.radius = 0.5 * c.diameter;
  b.length = c.shank_length;
  b.nose.crh = c.crh;
  b.nose.length = noseLength(b.radius, c.crh);
  const ProjectileMass m = projectileMass(b.nose, b.radius, b.length);
  b.nose.tipDistance = m.tipDistance;
  b.normal = {0, 1, 0};
  b.friction = c.friction;
  b.freedom = c.freedom == "all" ? BodyFreedom::all : BodyFreedom::axial;
  b.mass = c.mass;
  b.axialInertia = c.axial_inertia.value_or(c.mass * m.axial);
  b.transverseInertia = c.transverse_inertia.value_or(c.mass * m.transverse);
  return b;
}

Shot shotAt(const ImpactConfig& c, const Box& box) {
  Shot s;
  s.face = int(std::find(faces.begin(), faces.end(), c.face) - faces.begin());
  const int axis = boxPlaneAxis(s.face), side = boxPlaneSide(s.face);
  const Vec3 inward = double(-side) * axisVector(axis);
  const double tilt = c.angle * std::numbers::pi / 180.0;
  s.direction = std::cos(tilt) * inward + std::sin(tilt) * axisVector(tiltAxis(axis));
  // the axis turned on by the yaw, in the same plane (no yaw: the direction itself)
  const double turned = (c.angle + c.yaw) * std::numbers::pi / 180.0;
  s.axis = c.yaw > 0 ? std::cos(turned) * inward + std::sin(turned) * axisVector(tiltAxis(axis))
                     : s.direction;
  const Vec3 centre = 0.5 * (box.lo + box.hi);
  s.point = c.impact_point.value_or(centre);
  if (!c.impact_point) component(s.point, axis) = component(side > 0 ? box.hi : box.lo, axis);
  // on the face, within its rectangle
  const double plane = component(side > 0 ? box.hi : box.lo, axis);
  bool on = std::abs(component(s.point, axis) - plane) <= 1e-9 * norm(box.hi - box.lo);
  for (int d = 0; d < 3; ++d)
    if (d != axis)
      on = on && component(s.point, d) >= component(box.lo, d) &&
           component(s.point, d) <= component(box.hi, d);
  if (!on)
    throw ConfigError(fmt::format(
        "protocol.impact_point = [{}, {}, {}]: not on the face {} struck; allowed: a point of "
        "that face of the specimen's box [{}, {}, {}] - [{}, {}, {}] m",
        s.point.x, s.point.y, s.point.z, c.face, box.lo.x, box.lo.y, box.lo.z, box.hi.x, box.hi.y,
        box.hi.z));
  return s;
}

double projectileReach(const Body& b, const Vec3& n, const TriangleMesh* mesh) {
  if (mesh) {  // the farthest vertex: dot(R v, n) = dot(v, R^T n)
    const auto rows = rotationRows(b.orientation);
    const Vec3 local = n.x * rows[0] + n.y * rows[1] + n.z * rows[2];
    double best = dot(mesh->vertex.front(), local);
    for (const Vec3& v : mesh->vertex) best = std::max(best, dot(v, local));
    return best;
  }
  // a point position + (d - u) axis + rho e (d the tip's distance, e across the axis) gives
  // d n_a + (-u n_a + rho n_r) at best, with n_a = axis . n and n_r the length of n across it
  const double along = dot(b.normal, n), across = norm(n - along * b.normal);
  return b.nose.tipDistance * along + projectileSupport(b.nose, b.radius, b.length, -along, across);
}

void aimProjectile(Body& b, const Shot& shot, double standoff, double velocity,
                   const TriangleMesh* mesh) {
  b.normal = shot.axis;
  // its frame turned from +y onto its axis
  const Vec3 up{0, 1, 0}, turn = cross(up, shot.axis);
  const double sine = norm(turn), angle = std::atan2(sine, dot(up, shot.axis));
  b.orientation = rotationQuaternion(sine > 0 ? turn * (angle / sine)
                                              : (angle > 0 ? Vec3{angle, 0, 0} : Vec3{}));
  // yawed: its lowest point toward the face `lead` ahead of its centre along the line
  double lead = b.nose.tipDistance;
  if (!(shot.axis == shot.direction)) {
    const Vec3 inward = double(-boxPlaneSide(shot.face)) * axisVector(boxPlaneAxis(shot.face));
    lead = projectileReach(b, inward, mesh) / dot(shot.direction, inward);
  }
  b.position = shot.point - (standoff + lead) * shot.direction;
  b.velocity = velocity * shot.direction;
  b.angularVelocity = b.angularMomentum = {};
}

}  // namespace demcrete
