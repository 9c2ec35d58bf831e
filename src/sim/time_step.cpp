#include "sim/time_step.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>

namespace demcrete {

namespace {

struct Stiffness {
  std::vector<double> translation, rotation;
};

template <class List, class Ratio>
void addStiffness(const List& list, const Particles& p, const StiffnessCoefficients& coefficients,
                  Ratio normalRatio, Stiffness& k) {
  for (std::size_t c = 0; c < list.size(); ++c) {
    const Index i = list.a[c], j = list.b[c];
    const double distance = norm(p.position[j] - p.position[i]);
    const double ratio = normalRatio(c, distance, p.radius[i] + p.radius[j]);
    if (ratio <= 0) continue;
    const PairConstants pc = pairConstants(coefficients, p.radius[i], p.radius[j]);
    const double kn = ratio * pc.kn, armA = armOfA(distance, p.radius[i], p.radius[j]);
    k.translation[i] += std::max(kn, pc.ks);
    k.translation[j] += std::max(kn, pc.ks);
    k.rotation[i] += pc.ks * armA * armA + pc.kr;
    k.rotation[j] += pc.ks * (distance - armA) * (distance - armA) + pc.kr;
  }
}

// sqrt(m / K) and sqrt(I / K_rot), the smaller; +infinity without stiffness
std::vector<double> stepsOf(const Particles& p, const Stiffness& k) {
  std::vector<double> dt(p.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (k.translation[i] > 0) dt[i] = std::sqrt(p.mass[i] / k.translation[i]);
    if (k.rotation[i] > 0) dt[i] = std::min(dt[i], std::sqrt(p.inertia[i] / k.rotation[i]));
  }
  return dt;
}

}  // namespace

std::vector<double> criticalTimeSteps(const Particles& p, const Links& links,
                                      const Contacts& contacts, const LinkLaw& linkLaw,
                                      const ContactLaw& contactLaw,
                                      const BodyContacts& bodyContacts,
                                      const SphereStiffness* extra) {
  Stiffness k{std::vector<double>(p.size(), 0.0), std::vector<double>(p.size(), 0.0)};
  addStiffness(
      links, p, linkLaw.stiffness,
      [&](std::size_t c, double distance, double touching) {
        if (links.state.broken(c)) return distance <= touching ? 1.0 : 0.0;
        return linkLaw.normalLaw.stiffnessRatio(distance, links.state.get(c).normal);
      },
      k);
  addStiffness(
      contacts, p, contactLaw.stiffness,
      [](std::size_t, double distance, double touching) {
        return distance <= touching ? 1.0 : 0.0;
      },
      k);
  // a touching body adds the normal stiffness of a contact with R_avg = R
  for (std::size_t c = 0; c < bodyContacts.size(); ++c) {
    if (!(bodyContacts.results.normalForce[c] > 0)) continue;
    const Index i = bodyContacts.a[c];
    const PairConstants pc = pairConstants(contactLaw.stiffness, p.radius[i], p.radius[i]);
    k.translation[i] += pc.kn;
    k.rotation[i] += pc.ks * p.radius[i] * p.radius[i];
  }
  if (extra)
    for (std::size_t i = 0; i < p.size(); ++i) {
      k.translation[i] += extra->translation[i];
      k.rotation[i] += extra->rotation[i];
    }
  return stepsOf(p, k);
}

std::vector<double> contactTimeSteps(const Particles& p, const Contacts& contacts,
                                     const ContactLaw& contactLaw) {
  Stiffness k{std::vector<double>(p.size(), 0.0), std::vector<double>(p.size(), 0.0)};
  addStiffness(
      contacts, p, contactLaw.stiffness, [](std::size_t, double, double) { return 1.0; }, k);
  // a sphere without candidates: one contact with a sphere of its own radius
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (k.translation[i] > 0) continue;
    const PairConstants pc = pairConstants(contactLaw.stiffness, p.radius[i], p.radius[i]);
    k.translation[i] = std::max(pc.kn, pc.ks);
    k.rotation[i] = pc.ks * p.radius[i] * p.radius[i] + pc.kr;
  }
  return stepsOf(p, k);
}

DensityScaling scaleDensity(Particles& p, const std::vector<double>& critical, double safety,
                            double target, Index begin, Index end, const Ranks& ranks) {
  DensityScaling s;
  std::array<ExactSum, 1> sum;
  for (Index i = begin; i < end; ++i) {
    const double stable = safety * critical[i];
    const double factor = stable < target ? (target / stable) * (target / stable) : 1.0;
    p.mass[i] *= factor;
    p.inertia[i] *= factor;
    p.densityScale[i] *= factor;
    s.maxFactor = std::max(s.maxFactor, p.densityScale[i]);
    sum[0].add(p.densityScale[i]);
  }
  s.maxFactor = ranks.max(s.maxFactor);
  ranks.sum(sum);
  const auto spheres = double(ranks.sum(std::int64_t(end - begin)));
  s.meanFactor = spheres > 0 ? sum[0].value() / spheres : 1.0;
  return s;
}

double medianTimeStep(const std::vector<double>& critical, Index begin, Index end,
                      const Ranks& ranks) {
  const std::string_view mine(reinterpret_cast<const char*>(critical.data() + begin),
                              std::size_t(end - begin) * sizeof(double));
  std::string all, median(sizeof(double), '\0');
  ranks.gatherToRoot(mine, [&](std::string_view piece) { all.append(piece); });
  if (ranks.root()) {
    std::vector<double> sorted(all.size() / sizeof(double));
    std::memcpy(sorted.data(), all.data(), all.size());
    std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 2), sorted.end());
    std::memcpy(median.data(), &sorted[sorted.size() / 2], sizeof(double));
  }
  ranks.broadcast(median);
  double m;
  std::memcpy(&m, median.data(), sizeof m);
  return m;
}

}  // namespace demcrete
