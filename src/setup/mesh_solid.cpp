#include "setup/mesh_solid.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace demcrete {

namespace {

void addOuter(SecondMoments& m, const Vec3& p, double w) {
  m.xx += w * p.x * p.x;
  m.yy += w * p.y * p.y;
  m.zz += w * p.z * p.z;
  m.xy += w * p.x * p.y;
  m.yz += w * p.y * p.z;
  m.zx += w * p.z * p.x;
}

}  // namespace

MeshSolid meshSolid(const TriangleMesh& mesh) {
  MeshSolid s;
  if (mesh.vertex.empty()) return s;
  // the reference point: the centre of the bounding box
  Vec3 lo = mesh.vertex[0], hi = lo;
  for (const Vec3& v : mesh.vertex) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  const Vec3 o = 0.5 * (lo + hi);
  // the signed tetrahedra from o
  double volume = 0;
  Vec3 first;  // int (x - o) dV
  SecondMoments about;
  for (const auto& t : mesh.triangle) {
    const Vec3 p = mesh.vertex[t[0]] - o, q = mesh.vertex[t[1]] - o, r = mesh.vertex[t[2]] - o;
    const double v = dot(p, cross(q, r)) / 6.0;
    const Vec3 sum = p + q + r;
    volume += v;
    first += (v / 4.0) * sum;
    const double w = v / 20.0;
    addOuter(about, p, w);
    addOuter(about, q, w);
    addOuter(about, r, w);
    addOuter(about, sum, w);
  }
  s.volume = volume;
  if (volume == 0) return s;
  // the centroid, and the moments moved to it: M_c = M_o - V c c^T for c = centroid - o
  const Vec3 c = first * (1.0 / volume);
  s.centroid = o + c;
  s.moment = about;
  addOuter(s.moment, c, -volume);
  return s;
}

double alongMoment(const SecondMoments& m, const Vec3& a) {
  return m.xx * a.x * a.x + m.yy * a.y * a.y + m.zz * a.z * a.z +
         2 * (m.xy * a.x * a.y + m.yz * a.y * a.z + m.zx * a.z * a.x);
}

double inertiaAbout(const SecondMoments& m, const Vec3& a) {
  return m.xx + m.yy + m.zz - alongMoment(m, a);
}

double windingNumber(const TriangleMesh& mesh, const Vec3& p) {
  double sum = 0;
  for (const auto& t : mesh.triangle) {
    const Vec3 a = mesh.vertex[t[0]] - p, b = mesh.vertex[t[1]] - p, c = mesh.vertex[t[2]] - p;
    const double la = norm(a), lb = norm(b), lc = norm(c);
    // tan(omega / 2) = a . (b x c) / (la lb lc + (a . b) lc + (b . c) la + (c . a) lb)
    const double num = dot(a, cross(b, c));
    const double den = la * lb * lc + dot(a, b) * lc + dot(b, c) * la + dot(c, a) * lb;
    sum += 2 * std::atan2(num, den);
  }
  return sum / (4 * std::numbers::pi);
}

}  // namespace demcrete
