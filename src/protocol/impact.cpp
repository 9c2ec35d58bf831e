#include "protocol/impact.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include "detect/mesh_contact.hpp"
#include "protocol/runner.hpp"
#include "setup/config_reader.hpp"
#include "setup/mesh_solid.hpp"
#include "sim/sphere_record.hpp"

namespace demcrete {

namespace {

int bodyNamed(const std::vector<Body>& bodies, const std::string& name) {
  for (std::size_t n = 0; n < bodies.size(); ++n)
    if (bodies[n].name == name) return int(n);
  return -1;
}

}  // namespace

ImpactWatch impactWatch(const Simulation& sim, const Protocol& protocol) {
  ImpactWatch w;
  bool needed = false;
  for (const Stage& s : protocol.stages)
    needed = needed || s.stop.projectileExit || s.stop.projectileStopped;
  for (std::size_t n = 0; n < sim.bodies.size(); ++n)
    if (sim.bodies[n].name == "projectile" && sim.bodies[n].freedom != BodyFreedom::prescribed)
      w.projectile = int(n);
  if (w.projectile < 0) {
    if (needed)
      throw ConfigError(
          "protocol: a stage stops on the projectile (projectile_exit, projectile_stopped), but "
          "there is none; allowed: those stop tests with type = \"impact\"");
    return w;
  }
  const ImpactConfig& c = protocol.config.impact;
  w.face = bodyNamed(sim.bodies, c.face);
  const std::string rear = std::string(c.face.substr(0, 2)) + (c.face[2] == 'h' ? "lo" : "hi");
  w.rear = bodyNamed(sim.bodies, rear);
  if (w.face < 0 || w.rear < 0 || sim.bodies[w.face].shape != BodyShape::plane ||
      sim.bodies[w.rear].shape != BodyShape::plane)
    throw ConfigError(fmt::format(
        "protocol.face = \"{}\": the specimen has no plane {} and {} opposite; allowed: a box "
        "specimen's face",
        c.face, c.face, rear));
  w.striking = c.velocity;
  w.stoppedFraction = c.stopped_fraction;
  w.stoppedTime = c.stopped_time;
  w.exitTime = c.residual_window;
  return w;
}

double lowestAlong(const Body& b, const Vec3& n, const TriangleMesh* mesh) {
  if (mesh) return dot(b.position, n) - projectileReach(b, -n, mesh);
  // a point tip - u axis + rho e (e across the axis) gives dot(tip, n) - (u n_a + rho n_r)
  // at best, with n_a = axis . n and n_r the length of n across the axis
  const Vec3 tip = b.position + b.nose.tipDistance * b.normal;
  const double along = dot(b.normal, n), across = norm(n - along * b.normal);
  return dot(tip, n) - projectileSupport(b.nose, b.radius, b.length, along, across);
}

ProjectileReading readProjectile(const Simulation& sim, const ImpactWatch& w) {
  ProjectileReading r;
  if (w.projectile < 0) return r;
  const Body& b = sim.bodies[w.projectile];
  const Body& face = sim.bodies[w.face];
  const Body& rear = sim.bodies[w.rear];
  r.speed = norm(b.velocity);
  r.depth = dot(face.position - (b.position + b.nose.tipDistance * b.normal), face.normal);
  const TriangleMesh* mesh = b.shape == BodyShape::mesh ? &sim.meshes()[b.mesh].local() : nullptr;
  r.beyondRear = lowestAlong(b, rear.normal, mesh) > dot(rear.position, rear.normal);
  return r;
}

std::size_t spheresOverlapping(const Body& b, const Sample& sample, const TriangleMesh* mesh) {
  std::size_t overlapping = 0;
  if (mesh) {
    // each centre in the body's frame; those beyond the farthest vertex plus their radius
    // are clear
    const auto rows = rotationRows(b.orientation);
    double bound = 0;
    for (const Vec3& v : mesh->vertex) bound = std::max(bound, norm(v));
    for (std::size_t i = 0; i < sample.size(); ++i) {
      const Vec3 d = sample.position[i] - b.position;
      const Vec3 x = d.x * rows[0] + d.y * rows[1] + d.z * rows[2];
      const double r = sample.radius[i];
      if (norm(x) >= bound + r) continue;
      bool touched = windingNumber(*mesh, x) > 0.5;
      for (Index t = 0; t < mesh->triangle.size() && !touched; ++t)
        touched = distanceToTriangle(x, *mesh, t) < r;
      if (touched) ++overlapping;
    }
    return overlapping;
  }
  for (std::size_t i = 0; i < sample.size(); ++i)
    if (surfaceOf(b, sample.position[i]).distance < sample.radius[i]) ++overlapping;
  return overlapping;
}

Body impactProjectile(const ImpactConfig& c, const Sample& sample) {
  if (sample.shape.kind != ShapeKind::box)
    throw ConfigError(fmt::format(
        "protocol.type = \"impact\": the sample is a {}; allowed: a box sample (a slab)",
        shapeName(sample.shape.kind)));
  Body b = projectileBody(c);
  const TriangleMesh triangles = projectileMesh(c);
  const TriangleMesh* mesh = triangles.triangle.empty() ? nullptr : &triangles;
  const Shot shot = shotAt(c, sample.box);
  const double rMin = *std::min_element(sample.radius.begin(), sample.radius.end());
  const double standoff = c.standoff.value_or(rMin);
  aimProjectile(b, shot, standoff, c.velocity, mesh);
  const std::size_t overlapping = spheresOverlapping(b, sample, mesh);
  if (overlapping > 0)
    throw ConfigError(fmt::format(
        "protocol.standoff = {} m: the projectile overlaps {} spheres of the target at the "
        "start; allowed: a standoff (or impact_point, angle, yaw) that leaves it clear of them",
        standoff, overlapping));
  // the shot line reaches the face after standoff / velocity
  if (c.duration <= standoff / c.velocity)
    throw ConfigError(fmt::format(
        "protocol.duration = {} s: the projectile reaches the target only after {} s, so no "
        "stop test can be met; allowed: longer",
        c.duration, standoff / c.velocity));
  return b;
}

Craters cratersOf(const Particles& p, const std::vector<Vec3>& start,
                  const std::vector<std::uint32_t>& linksAtStart,
                  const std::vector<std::uint32_t>& linksNow, const Box& box, const Shot& shot) {
  const std::size_t n = p.size();
  if (n == 0) return {};
  const int axis = boxPlaneAxis(shot.face), side = boxPlaneSide(shot.face);
  const int h = axis == 0 ? 1 : 0, v = axis == 2 ? 1 : 2;  // the face's two axes
  const double face = component(side > 0 ? box.hi : box.lo, axis);
  const double thickness = component(box.hi - box.lo, axis);
  double diameters = 0, solid = 0, rMin = p.radius[0];
  for (std::size_t i = 0; i < n; ++i) {
    diameters += 2 * p.radius[i];
    solid += 4.0 / 3.0 * std::numbers::pi * p.radius[i] * p.radius[i] * p.radius[i];
    rMin = std::min(rMin, p.radius[i]);
  }
  const double meanDiameter = diameters / double(n);
  const Vec3 size = box.hi - box.lo;
  const double compacity = solid / (size.x * size.y * size.z);
  const double cell = 0.25 * rMin;
  // the target's own drift (a free slab takes the projectile's momentum): the median
  // displacement, component by component, robust to the spheres thrown out
  Vec3 drift;
  std::vector<double> moved(n);
  for (int d = 0; d < 3; ++d) {
    for (std::size_t i = 0; i < n; ++i) moved[i] = component(p.position[i] - start[i], d);
    std::nth_element(moved.begin(), moved.begin() + long(n / 2), moved.end());
    component(drift, d) = moved[n / 2];
  }
  std::vector<std::pair<long, long>> footprint[2];  // covered cells, then sorted and unique
  Craters out;
  for (std::size_t i = 0; i < n; ++i) {
    const bool away = norm(p.position[i] - start[i] - drift) > meanDiameter;
    const bool loose = linksAtStart[i] > 0 && linksNow[i] == 0;
    if (!away && !loose) continue;
    const bool entry = double(side) * (face - component(start[i], axis)) < 0.5 * thickness;
    Crater& c = entry ? out.entry : out.exit;
    ++c.spheres;
    const double r = p.radius[i];
    c.volume += 4.0 / 3.0 * std::numbers::pi * r * r * r / compacity;
    // the cells whose centres its disc covers
    const double x = component(start[i], h), y = component(start[i], v);
    for (long a = long(std::floor((x - r) / cell)); a <= long(std::floor((x + r) / cell)); ++a)
      for (long b = long(std::floor((y - r) / cell)); b <= long(std::floor((y + r) / cell)); ++b) {
        const double dx = (double(a) + 0.5) * cell - x, dy = (double(b) + 0.5) * cell - y;
        if (dx * dx + dy * dy <= r * r) footprint[entry ? 0 : 1].push_back({a, b});
      }
  }
  for (int k = 0; k < 2; ++k) {
    std::sort(footprint[k].begin(), footprint[k].end());
    const auto cells = std::unique(footprint[k].begin(), footprint[k].end()) - footprint[k].begin();
    const double area = double(cells) * cell * cell;
    (k == 0 ? out.entry : out.exit).diameter = 2 * std::sqrt(area / std::numbers::pi);
  }
  return out;
}

Craters cratersOf(const Simulation& sim, const std::vector<Vec3>& start, const Box& box,
                  const Shot& shot) {
  const std::size_t n = sim.particles.size();
  std::vector<std::uint32_t> atStart = sim.removedLinksPerSphere(), now(n, 0);
  atStart.resize(n, 0);
  const Links& l = sim.links;
  for (std::size_t k = 0; k < l.size(); ++k) {
    ++atStart[l.a[k]];
    ++atStart[l.b[k]];
    if (l.state.broken(k)) continue;
    ++now[l.a[k]];
    ++now[l.b[k]];
  }
  const Domain& d = sim.domain();
  if (!d.several()) return cratersOf(sim.particles, start, atStart, now, box, shot);
  // on several ranks: every rank's own spheres to rank 0, in gid order, and the craters of
  // one rank there (`start` is the rank's own: protocol/macro_state.hpp)
  struct Own {
    Vec3 position, start;
    double radius;
    std::uint32_t atStart, now;
  };
  std::string mine, all;
  for (Index i = d.ownedBegin; i < d.ownedEnd; ++i)
    putRaw(mine, Own{sim.particles.position[i], start[i - d.ownedBegin], sim.particles.radius[i],
                     atStart[i], now[i]});
  d.ranks->gatherToRoot(mine, [&](std::string_view piece) { all.append(piece); });
  if (!d.ranks->root()) return {};
  Particles p;
  std::vector<Vec3> from;
  std::vector<std::uint32_t> linksThen, linksNow;
  for (std::size_t at = 0; at < all.size();) {
    const Own o = takeRaw<Own>(all, at);
    p.position.push_back(o.position);
    p.radius.push_back(o.radius);
    from.push_back(o.start);
    linksThen.push_back(o.atStart);
    linksNow.push_back(o.now);
  }
  return cratersOf(p, from, linksThen, linksNow, box, shot);
}

namespace {

// the summary's "projectile": its shape, mass and inertia
nlohmann::ordered_json projectileJson(const ImpactConfig& c, const Body& projectile) {
  nlohmann::ordered_json j;
  if (c.nose == "stl")
    j = {{"nose", c.nose},
         {"file", c.file},
         {"scale", c.scale},
         {"axis", {c.axis.x, c.axis.y, c.axis.z}},
         {"tip_distance", projectile.nose.tipDistance}};
  else
    j = {{"nose", c.nose},
         {"crh", c.crh},
         {"diameter", c.diameter},
         {"shank_length", c.shank_length},
         {"nose_length", projectile.nose.length}};
  j["mass"] = projectile.mass;
  j["axial_inertia"] = projectile.axialInertia;
  j["transverse_inertia"] = projectile.transverseInertia;
  j["freedom"] = c.freedom;
  return j;
}

}  // namespace

nlohmann::ordered_json impactJson(const ImpactConfig& c, const Sample& sample, const RunLog& log,
                                  const ImpactWatch& watch, const Body& projectile, double dt,
                                  const std::vector<BrokenLink>& broken, const Craters& craters) {
  const Shot shot = shotAt(c, sample.box);
  // the residual velocity: the mean along the shot line over the last window of rows
  double sum = 0;
  std::size_t rows = 0;
  const double end = log.rows.empty() ? 0 : log.rows.back().time;
  for (auto m = log.rows.rbegin(); m != log.rows.rend() && m->time >= end - c.residual_window;
       ++m, ++rows)
    sum += dot(m->bodies.at(watch.projectile).velocity, shot.direction);
  const double residual = rows > 0 ? sum / double(rows) : 0;
  const std::string stoppedBy = log.stages.empty() ? "" : log.stages.back().stoppedBy;
  // the links broken by depth from the struck face
  const int axis = boxPlaneAxis(shot.face), side = boxPlaneSide(shot.face);
  const double thickness = component(sample.box.hi - sample.box.lo, axis);
  const double face = component(side > 0 ? sample.box.hi : sample.box.lo, axis);
  constexpr int bins = 10;
  std::vector<std::size_t> counts(bins, 0);
  for (const BrokenLink& l : broken) {
    const double depth = double(side) * (face - component(l.midpoint, axis));
    counts[std::size_t(std::clamp(int(depth / thickness * bins), 0, bins - 1))]++;
  }
  const double rMin = *std::min_element(sample.radius.begin(), sample.radius.end());
  auto vec = [](const Vec3& v) { return nlohmann::ordered_json::array({v.x, v.y, v.z}); };
  return {{"face", c.face},
          {"impact_point", vec(shot.point)},
          {"direction", vec(shot.direction)},
          {"target_box", {{"lo", vec(sample.box.lo)}, {"hi", vec(sample.box.hi)}}},
          {"striking_velocity", c.velocity},
          {"residual_velocity", residual},
          {"residual_rows", rows},
          {"perforated", log.exitTime >= 0},
          {"exit_time", log.exitTime >= 0 ? nlohmann::ordered_json(log.exitTime) : nullptr},
          {"stopped_by", stoppedBy},
          {"penetration_depth", log.penetration},
          {"kinetic_energy_lost",
           0.5 * projectile.mass * (c.velocity * c.velocity - residual * residual)},
          {"travel_per_step", c.velocity * dt / rMin},
          {"largest_radius", *std::max_element(sample.radius.begin(), sample.radius.end())},
          {"target_thickness", thickness},
          {"broken_links_by_depth",
           {{"bin", thickness / bins}, {"counts", counts}, {"total", broken.size()}}},
          {"entry_crater",
           {{"diameter", craters.entry.diameter},
            {"volume", craters.entry.volume},
            {"spheres", craters.entry.spheres}}},
          {"exit_crater",
           {{"diameter", craters.exit.diameter},
            {"volume", craters.exit.volume},
            {"spheres", craters.exit.spheres}}},
          {"projectile", projectileJson(c, projectile)}};
}

}  // namespace demcrete
