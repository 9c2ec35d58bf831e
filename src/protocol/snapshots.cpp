#include "protocol/snapshots.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "boundary/membrane_pressure.hpp"
#include "detect/mesh_grid.hpp"
#include "record/body_polydata.hpp"
#include "record/durable_file.hpp"
#include "record/mesh_polydata.hpp"
#include "record/vtk_polydata.hpp"
#include "sim/interaction_forces.hpp"
#include "sim/membrane_loop.hpp"

namespace demcrete {

namespace {

double coordinate(const Vec3& v, int axis) { return axis == 0 ? v.x : (axis == 1 ? v.y : v.z); }

// an interaction as its line shows it: its spheres' indices in the file and its values
struct Line {
  std::int64_t a = 0, b = 0;
  double normalForce = 0, shearForce = 0;
  InteractionState state = InteractionState::none;
  bool link = false;
};

// whether interaction k of a list is drawn: a link or a touching contact, both spheres shown
// (on several ranks, by the rank of its sphere a: sim/domain.hpp)
template <class List>
bool drawn(const List& list, bool isLink, const Domain& d, const std::vector<std::int64_t>& shown,
           std::size_t k) {
  if (!isLink && list.results.state[k] == InteractionState::none) return false;  // apart
  return d.owned(list.a[k]) && shown[list.a[k]] >= 0 && shown[list.b[k]] >= 0;
}

// each interaction of one list that is drawn, in order, to `each`
template <class List, class Each>
void forEachLine(const List& list, bool isLink, const Domain& d,
                 const std::vector<std::int64_t>& shown, const Particles& p, const Each& each) {
  for (std::size_t k = 0; k < list.size(); ++k) {
    if (!drawn(list, isLink, d, shown, k)) continue;
    const InteractionState s = list.results.state[k];
    const std::int64_t a = shown[list.a[k]], b = shown[list.b[k]];
    // the shear force: the force on b less its part along the centres' line
    const Vec3 d = p.position[list.b[k]] - p.position[list.a[k]];
    const Vec3 n = (1.0 / norm(d)) * d;
    const Vec3 f = forceOnB(list, k);
    each(Line{a, b, list.results.normalForce[k], norm(f - dot(f, n) * n), s, isLink});
  }
}

constexpr const char* sphereFilePrefix = "snapshots/spheres_";

std::string bodyFile(std::size_t body, const std::string& step) {
  return fmt::format("snapshots/body{}_{}.vtp", body, step);
}

// the box of the spheres, what a plane or an unbounded wall is drawn across (over the ranks'
// own spheres: a collective)
Box sphereExtent(const Particles& p, const Domain& d) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Box b{{inf, inf, inf}, {-inf, -inf, -inf}};
  for (std::size_t i = d.ownedBegin; i < d.ownedEnd; ++i) {
    const Vec3& x = p.position[i];
    const double r = p.radius[i];
    b.lo = {std::min(b.lo.x, x.x - r), std::min(b.lo.y, x.y - r), std::min(b.lo.z, x.z - r)};
    b.hi = {std::max(b.hi.x, x.x + r), std::max(b.hi.y, x.y + r), std::max(b.hi.z, x.z + r)};
  }
  const Ranks& ranks = *d.ranks;
  b.lo = {ranks.min(b.lo.x), ranks.min(b.lo.y), ranks.min(b.lo.z)};
  b.hi = {ranks.max(b.hi.x), ranks.max(b.hi.y), ranks.max(b.hi.z)};
  return b.lo.x <= b.hi.x ? b : Box{};
}

// the membrane as it is: its triangles over the nodes' current positions, each with the
// fluid's force on it as the nodes take it (-p' A n, p' the pressure scaled to the
// specimen's surface, sim/membrane_loop.hpp; "force"), and the nodes' velocities
VtkPolyData membranePolyData(const MembraneBoundary& m, const std::vector<Body>& bodies,
                             int loadingAxis) {
  const double p = m.pressure * innerSurfaceRadius(m, bodies, loadingAxis) /
                   midSurfaceRadius(m, bodies, loadingAxis);
  const TriangleMesh placed{m.position, m.membrane.triangle};
  std::vector<Vec3> force;
  force.reserve(placed.triangle.size());
  for (const auto& t : placed.triangle)
    force.push_back(trianglePressureForce(p, m.position[t[0]], m.position[t[1]], m.position[t[2]]));
  VtkPolyData polydata = meshPolyData(placed, force);
  polydata.pointArray("velocity", m.velocity);
  return polydata;
}

// body n as drawn: a mesh at its pose now, with the force on each triangle (`force`: the
// simulation's triangleForces, a collective)
VtkPolyData bodyPolyData(const Simulation& sim, std::size_t n, const Box& extent,
                         const std::vector<Vec3>& force) {
  const Body& b = sim.bodies[n];
  if (b.shape == BodyShape::membrane && sim.membrane && sim.membrane->body == int(n))
    return membranePolyData(*sim.membrane, sim.bodies, sim.loadingAxis());
  if (b.shape != BodyShape::mesh) return analyticBodyPolyData(b, extent);
  const TriangleMesh& local = sim.meshes()[b.mesh].local();
  const TriangleMesh placed{placedVertices(local.vertex, rotationRows(b.orientation), b.position),
                            local.triangle};
  return meshPolyData(placed, force);
}

}  // namespace

Snapshots::Snapshots(std::filesystem::path dir, SliceSettings slice, const Ranks& ranks)
    : dir_(std::move(dir)), slice_(slice), ranks_(&ranks) {}

void Snapshots::take(const Simulation& sim, const MacroReference& ref) {
  const Particles& p = sim.particles;
  const Domain& d = sim.domain();
  const Ranks& ranks = *d.ranks;
  const std::vector<std::uint32_t> broken = sim.brokenLinksPerSphere();
  // the spheres shown, and their index in the files; each array streamed to its file from
  // the simulation (record/vtk_polydata.hpp), nothing copied. On several ranks each rank
  // shows its own spheres, numbered after those of the ranks before it, and rank 0 writes
  // every rank's values in gid order: the files of one rank, byte for byte
  std::vector<std::int64_t> shown(p.size(), -1);
  std::vector<Index> order;  // the spheres shown, in the files' order
  for (std::size_t i = d.ownedBegin; i < d.ownedEnd; ++i) {
    if (slice_.axis >= 0 &&
        std::abs(coordinate(p.position[i], slice_.axis) - slice_.position) > 0.5 * slice_.thickness)
      continue;
    shown[i] = std::int64_t(order.size());
    order.push_back(Index(i));
  }
  const std::vector<double> counts = ranks.allGather(std::vector<double>{double(order.size())});
  std::int64_t before = 0, total = 0;
  for (std::size_t r = 0; r < counts.size(); ++r) {
    if (int(r) < ranks.rank()) before += std::int64_t(counts[r]);
    total += std::int64_t(counts[r]);
  }
  for (const Index i : order) shown[i] += before;
  exchangeGhostValues(d, shown);  // a line's sphere b may be another rank's
  auto perSphere = [&](auto value) {
    return vtkGathered(ranks, [&, value](VtkValueWriter& w) {
      for (const Index i : order) value(w, i);
    });
  };
  const VtkValues positions = perSphere([&](VtkValueWriter& w, Index i) { w.vec3(p.position[i]); });
  VtkPolyData spheres(std::size_t(total), positions);
  spheres.verticesForAllPoints();
  spheres.pointArray("radius", VtkType::float64, 1,
                     perSphere([&](VtkValueWriter& w, Index i) { w.f64(p.radius[i]); }));
  spheres.pointArray("displacement", VtkType::float64, 3,
                     perSphere([&](VtkValueWriter& w, Index i) {
                       w.vec3(p.position[i] - ref.position0[i - d.ownedBegin]);
                     }));
  spheres.pointArray("velocity", VtkType::float64, 3,
                     perSphere([&](VtkValueWriter& w, Index i) { w.vec3(p.velocity[i]); }));
  spheres.pointArray("broken_links", VtkType::int32, 1, perSphere([&](VtkValueWriter& w, Index i) {
                       w.i32(std::int32_t(broken[i]));
                     }));
  spheres.pointArray("sample_index", VtkType::int32, 1, perSphere([&](VtkValueWriter& w, Index i) {
                       w.i32(std::int32_t(p.sampleIndex[i]));
                     }));

  // the links, then the contacts that touch, as lines between the spheres shown (each list
  // gathered from the ranks on its own: all links come before the contacts)
  auto perLine = [&](auto value) {
    const VtkValues links = vtkGathered(ranks, [&, value](VtkValueWriter& w) {
      forEachLine(sim.links, true, d, shown, p, [&](const Line& l) { value(w, l); });
    });
    const VtkValues contacts = vtkGathered(ranks, [&, value](VtkValueWriter& w) {
      forEachLine(sim.contacts, false, d, shown, p, [&](const Line& l) { value(w, l); });
    });
    return [links, contacts](VtkValueWriter& w) {
      links(w);
      contacts(w);
    };
  };
  std::int64_t lines = 0;
  for (std::size_t k = 0; k < sim.links.size(); ++k) lines += drawn(sim.links, true, d, shown, k);
  for (std::size_t k = 0; k < sim.contacts.size(); ++k)
    lines += drawn(sim.contacts, false, d, shown, k);
  lines = ranks.sum(lines);
  VtkPolyData interactions(std::size_t(total), positions);
  interactions.lines(std::size_t(lines), perLine([](VtkValueWriter& w, const Line& l) {
                       w.i64(l.a);
                       w.i64(l.b);
                     }));
  interactions.cellArray("normal_force", VtkType::float64, 1,
                         perLine([](VtkValueWriter& w, const Line& l) { w.f64(l.normalForce); }));
  interactions.cellArray("shear_force", VtkType::float64, 1,
                         perLine([](VtkValueWriter& w, const Line& l) { w.f64(l.shearForce); }));
  interactions.cellArray("state", VtkType::int32, 1, perLine([](VtkValueWriter& w, const Line& l) {
                           w.i32(std::int32_t(l.state));
                         }));
  interactions.cellArray("link", VtkType::int32, 1,
                         perLine([](VtkValueWriter& w, const Line& l) { w.i32(l.link ? 1 : 0); }));

  if (ranks.root()) std::filesystem::create_directories(dir_ / "snapshots");
  const std::string step = fmt::format("{:09d}", sim.steps());
  const std::string sphereFile = sphereFilePrefix + step + ".vtp";
  const std::string interactionFile = "snapshots/interactions_" + step + ".vtp";
  spheres.write(dir_ / sphereFile, ranks);
  interactions.write(dir_ / interactionFile, ranks);
  const Box extent = sphereExtent(p, d);
  std::vector<std::vector<Vec3>> triangleForces(sim.bodies.size());
  for (std::size_t n = 0; n < sim.bodies.size(); ++n)
    if (sim.bodies[n].shape == BodyShape::mesh) triangleForces[n] = sim.triangleForces(Index(n));
  spheres_.emplace_back(sim.time(), sphereFile);
  interactions_.emplace_back(sim.time(), interactionFile);
  if (!ranks.root()) return;  // the collections and the bodies: rank 0's alone
  unsynced_.push_back(dir_ / sphereFile);
  unsynced_.push_back(dir_ / interactionFile);
  writePvd(dir_ / "spheres.pvd", spheres_);
  writePvd(dir_ / "interactions.pvd", interactions_);

  // the bodies, a file each, and their collection: every snapshot's, one part per body
  for (std::size_t n = 0; n < sim.bodies.size(); ++n) {
    const std::string file = bodyFile(n, step);
    bodyPolyData(sim, n, extent, triangleForces[n]).write(dir_ / file);
    unsynced_.push_back(dir_ / file);
  }
  if (sim.bodies.empty()) return;
  Entries bodies;
  std::vector<int> parts;
  const std::size_t prefix = std::string(sphereFilePrefix).size();
  for (const auto& [time, file] : spheres_)
    for (std::size_t n = 0; n < sim.bodies.size(); ++n) {
      bodies.emplace_back(time, bodyFile(n, file.substr(prefix, file.size() - prefix - 4)));
      parts.push_back(int(n));
    }
  writePvd(dir_ / "bodies.pvd", bodies, parts);
}

void Snapshots::restore(Entries spheres, Entries interactions) {
  spheres_ = std::move(spheres);
  interactions_ = std::move(interactions);
  if (spheres_.empty() || !ranks_->root()) return;
  writePvd(dir_ / "spheres.pvd", spheres_);
  writePvd(dir_ / "interactions.pvd", interactions_);
}

void Snapshots::sync() {
  if (unsynced_.empty()) return;
  for (const std::filesystem::path& file : unsynced_) syncFile(file);
  syncFolder(dir_ / "snapshots");
  syncFolder(dir_);  // where the snapshots folder itself is listed
  unsynced_.clear();
}

}  // namespace demcrete
