#include "record/compacity_profile.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace demcrete {
namespace {

constexpr int gaussPoints = 16;  // Gauss-Legendre nodes per piece between two kinks
constexpr double sphereVolumeFactor = 4.0 / 3.0 * std::numbers::pi;

// the nodes and weights of Gauss-Legendre on [-1, 1], by Newton's method on P_n
struct GaussLegendre {
  std::array<double, gaussPoints> node{}, weight{};
  GaussLegendre() {
    constexpr int n = gaussPoints;
    constexpr int newtonSteps = 100;
    constexpr double converged = 1e-15;
    for (int i = 0; i < n; ++i) {
      double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
      double derivative = 1;
      for (int step = 0; step < newtonSteps; ++step) {
        double p0 = 1, p1 = x;  // P_0, P_1, then up to P_n by the three-term recurrence
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        derivative = n * (x * p1 - p0) / (x * x - 1);
        const double dx = p1 / derivative;
        x -= dx;
        if (std::abs(dx) < converged) break;
      }
      node[i] = x;
      weight[i] = 2 / ((1 - x * x) * derivative * derivative);
    }
  }
};

// the integral of sqrt(s^2 - x^2) from 0 to x, |x| <= s
double underCircle(double s, double x) {
  const double u = std::clamp(x / s, -1.0, 1.0);
  return 0.5 * s * s * (u * std::sqrt(1 - u * u) + std::asin(u));
}

// the area of the disc of radius s about the origin inside [x0, x1] x [y0, y1]
double discInRectangle(double s, double x0, double x1, double y0, double y1) {
  const double xa = std::max(x0, -s), xb = std::min(x1, s);
  if (!(xa < xb) || !(y0 < y1)) return 0;
  // pieces of x between the points where the circle crosses y = y0 or y = y1
  std::array<double, 6> cut{xa, xb, xb, xb, xb, xb};  // unused ones: empty pieces at xb
  int cuts = 2;
  for (double y : {y0, y1})
    if (std::abs(y) < s) {
      const double x = std::sqrt(s * s - y * y);
      cut[cuts++] = std::clamp(-x, xa, xb);
      cut[cuts++] = std::clamp(x, xa, xb);
    }
  std::sort(cut.begin(), cut.end());
  double area = 0;
  for (std::size_t k = 0; k + 1 < cut.size(); ++k) {
    const double p = cut[k], q = cut[k + 1];
    if (!(q > p)) continue;
    const double m = 0.5 * (p + q), c = std::sqrt(std::max(0.0, s * s - m * m));
    if (std::min(c, y1) <= std::max(-c, y0)) continue;  // the chord misses [y0, y1] here
    const double circle = underCircle(s, q) - underCircle(s, p);
    const double top = c < y1 ? circle : y1 * (q - p);
    const double bottom = -c > y0 ? -circle : y0 * (q - p);
    area += top - bottom;
  }
  return area;
}

// the area of the disc of radius s whose centre lies at distance d from the centre of the
// circle of radius a, inside that circle
double discInCircle(double s, double d, double a) {
  if (d >= a + s) return 0;
  if (d <= std::abs(a - s)) return std::numbers::pi * std::min(a, s) * std::min(a, s);
  const double ca = std::clamp((d * d + a * a - s * s) / (2 * d * a), -1.0, 1.0);
  const double cs = std::clamp((d * d + s * s - a * a) / (2 * d * s), -1.0, 1.0);
  const double k = (-d + a + s) * (d + a - s) * (d - a + s) * (d + a + s);
  return a * a * std::acos(ca) + s * s * std::acos(cs) - 0.5 * std::sqrt(std::max(0.0, k));
}

}  // namespace

double sphereVolumeDeeperThan(const Box& box, const SampleShape& shape, const Vec3& centre,
                              double radius, double depth) {
  static const GaussLegendre gauss;
  const int axis = shape.round() ? shape.axis : 2;
  const double along = component(centre, axis);
  const double lo = std::max(along - radius, component(box.lo, axis) + depth);
  const double hi = std::min(along + radius, component(box.hi, axis) - depth);
  if (!(lo < hi)) return 0;

  // the slice's area as a function of its radius s, and the radii where it has a kink
  std::array<double, 8> kinkRadius{};
  int kinks = 0;
  double inner = 0, distance = 0, x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  if (shape.round()) {
    inner = 0.5 * shape.diameter - depth;
    if (!(inner > 0)) return 0;
    distance = axisDistance(box, shape, centre);
    kinkRadius = {std::abs(inner - distance), inner + distance};
    kinks = 2;
  } else {
    x0 = box.lo.x + depth - centre.x, x1 = box.hi.x - depth - centre.x;
    y0 = box.lo.y + depth - centre.y, y1 = box.hi.y - depth - centre.y;
    if (!(x0 < x1 && y0 < y1)) return 0;
    for (double x : {x0, x1}) {
      kinkRadius[kinks++] = std::abs(x);
      for (double y : {y0, y1}) kinkRadius[kinks++] = std::hypot(x, y);
    }
    kinkRadius[kinks++] = std::abs(y0);
    kinkRadius[kinks++] = std::abs(y1);
  }
  auto slice = [&](double z) {
    const double s = std::sqrt(std::max(0.0, radius * radius - (z - along) * (z - along)));
    return shape.round() ? discInCircle(s, distance, inner) : discInRectangle(s, x0, x1, y0, y1);
  };

  // Gauss-Legendre between the kinks, where a slice's circle touches an edge or corner
  std::array<double, 2 * 8 + 2> cut{};
  cut.fill(hi);  // unused ones: empty pieces at hi
  cut[0] = lo;
  int cuts = 2;
  for (int k = 0; k < kinks; ++k)
    if (kinkRadius[k] < radius) {
      const double dz = std::sqrt(radius * radius - kinkRadius[k] * kinkRadius[k]);
      for (double z : {along - dz, along + dz})
        if (z > lo && z < hi) cut[cuts++] = z;
    }
  std::sort(cut.begin(), cut.end());
  // on each piece z = middle - half cos(theta), theta in [0, pi]: the area's (z - kink)^(3/2)
  // at a piece's ends becomes smooth in theta
  double volume = 0;
  for (std::size_t k = 0; k + 1 < cut.size(); ++k) {
    const double half = 0.5 * (cut[k + 1] - cut[k]), middle = 0.5 * (cut[k + 1] + cut[k]);
    if (!(half > 0)) continue;
    for (int g = 0; g < gaussPoints; ++g) {
      const double theta = 0.5 * std::numbers::pi * (1 + gauss.node[g]);
      volume += 0.5 * std::numbers::pi * gauss.weight[g] * half * std::sin(theta) *
                slice(middle - half * std::cos(theta));
    }
  }
  return volume;
}

double shapeVolumeDeeperThan(const Box& box, const SampleShape& shape, double depth) {
  if (shape.round()) {
    const double r = 0.5 * shape.diameter - depth, length = shape.length - 2 * depth;
    return r > 0 && length > 0 ? std::numbers::pi * r * r * length : 0;
  }
  const Vec3 s = box.size();
  const double x = s.x - 2 * depth, y = s.y - 2 * depth, z = s.z - 2 * depth;
  return x > 0 && y > 0 && z > 0 ? x * y * z : 0;
}

CompacityProfile compacityProfile(const Sample& sample, double binWidth, double bulkDepth) {
  CompacityProfile p;
  p.binWidth = binWidth;
  p.bulkDepth = bulkDepth;
  const Box& box = sample.box;
  const SampleShape& shape = sample.shape;
  const Vec3 size = box.size();
  const double deepest = shape.round() ? 0.5 * std::min(shape.diameter, shape.length)
                                       : 0.5 * std::min({size.x, size.y, size.z});
  if (!(binWidth > 0) || !(deepest > 0)) return p;
  const auto layers = static_cast<std::size_t>(std::ceil(deepest / binWidth));
  for (std::size_t k = 0; k < layers; ++k) p.edges.push_back(double(k) * binWidth);
  p.edges.push_back(deepest);

  // each sphere's volume deeper than each edge (and the bulk's depth): whole when the edge
  // lies above the sphere, none when below (the depth changes by at most the distance moved)
  std::vector<double> deeper(p.edges.size(), 0.0);
  double bulkSolid = 0;
  for (std::size_t i = 0; i < sample.size(); ++i) {
    const Vec3& c = sample.position[i];
    const double r = sample.radius[i], d = wallDistance(sample, c);
    const double whole = sphereVolumeFactor * r * r * r;
    auto volumeDeeper = [&](double t) {
      if (t <= d - r) return whole;
      if (t >= d + r) return 0.0;
      return sphereVolumeDeeperThan(box, shape, c, r, t);
    };
    for (std::size_t k = 0; k < p.edges.size(); ++k) deeper[k] += volumeDeeper(p.edges[k]);
    bulkSolid += volumeDeeper(bulkDepth);
  }
  for (std::size_t k = 0; k < layers; ++k) {
    const double volume = shapeVolumeDeeperThan(box, shape, p.edges[k]) -
                          shapeVolumeDeeperThan(box, shape, p.edges[k + 1]);
    p.fraction.push_back(volume > 0 ? (deeper[k] - deeper[k + 1]) / volume : 0);
  }

  // the layers near the wall against the bulk
  const double bulkVolume = shapeVolumeDeeperThan(box, shape, bulkDepth);
  if (!(bulkVolume > 0)) return p;
  p.bulk = bulkSolid / bulkVolume;
  if (!(p.bulk > 0)) return p;
  for (std::size_t k = 0; k < layers && p.edges[k] < bulkDepth; ++k) {
    p.deviation.push_back((p.fraction[k] - p.bulk) / p.bulk);
    if (std::abs(p.deviation.back()) > std::abs(p.worstDeviation))
      p.worstDeviation = p.deviation.back();
  }
  return p;
}

}  // namespace demcrete
