#include "record/sample_report.hpp"

#include <algorithm>
#include <cmath>

namespace demcrete {

Histogram histogram(const std::vector<double>& values, double lo, double hi, int bins) {
  Histogram h{lo, hi, std::vector<std::int64_t>(static_cast<std::size_t>(std::max(bins, 1)), 0)};
  const double width = (hi - lo) / double(h.counts.size());
  for (double v : values) {
    if (!(v >= lo && v <= hi)) continue;
    const auto bin = width > 0 ? static_cast<std::size_t>((v - lo) / width) : 0;
    ++h.counts[std::min(bin, h.counts.size() - 1)];
  }
  return h;
}

FabricTensor fabricTensor(const std::vector<Vec3>& directions) {
  FabricTensor f{};
  if (directions.empty()) return f;
  for (const Vec3& n : directions) {
    const double c[3] = {n.x, n.y, n.z};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) f[i][j] += c[i] * c[j];
  }
  for (auto& rowOfF : f)
    for (double& v : rowOfF) v /= double(directions.size());
  return f;
}

double fabricDeviator(const FabricTensor& fabric) {
  const double third = (fabric[0][0] + fabric[1][1] + fabric[2][2]) / 3;
  double dd = 0;  // F':F'
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double d = fabric[i][j] - (i == j ? third : 0.0);
      dd += d * d;
    }
  return std::sqrt(1.5 * dd);
}

namespace {

nlohmann::ordered_json histogramJson(const Histogram& h) {
  std::vector<double> edges(h.counts.size() + 1);
  for (std::size_t k = 0; k < edges.size(); ++k)
    edges[k] = h.lo + (h.hi - h.lo) * double(k) / double(h.counts.size());
  return {{"edges", edges}, {"counts", h.counts}};
}

nlohmann::ordered_json profileJson(const CompacityProfile& p) {
  return {
      {"depth", "distance to the nearest wall [m]; a cylinder's curved wall radially"},
      {"bin_width", p.binWidth},
      {"edges", p.edges},
      {"fraction", p.fraction},
      {"bulk_depth", p.bulkDepth},
      {"bulk", p.bulk},
      {"deviation", p.deviation},
      {"worst_deviation", p.worstDeviation},
      {"volumes", "exact slice areas, Gauss-Legendre along the slicing axis between kinks"},
  };
}

}  // namespace

nlohmann::ordered_json toJson(const SampleReport& r) {
  nlohmann::ordered_json fabric = nlohmann::ordered_json::array();
  for (const auto& rowOfF : r.fabric) fabric.push_back(rowOfF);
  nlohmann::ordered_json orientation = histogramJson(r.orientation_histogram);
  orientation["quantity"] = "|cos theta|, theta = angle between a link and the axial y axis";
  nlohmann::ordered_json radii = histogramJson(r.radius_histogram);
  radii["quantity"] = "radius [m]";
  nlohmann::ordered_json shape = {{"kind", shapeName(r.shape.kind)}};
  if (r.shape.round()) {
    shape["axis"] = std::string(1, "xyz"[r.shape.axis]);
    shape["diameter"] = r.shape.diameter;
    shape[r.shape.kind == ShapeKind::disc ? "thickness" : "height"] = r.shape.length;
  }
  return {
      {"source", r.source},
      {"n_particles", r.n_particles},
      {"shape", shape},
      {"box", {r.box.x, r.box.y, r.box.z}},
      {"volume", r.volume},
      {"seed", r.seed},
      {"compacity", r.compacity},
      {"r_min", r.r_min},
      {"r_max", r.r_max},
      {"r_mean", r.r_mean},
      {"max_overlap", r.max_overlap},
      {"max_wall_overlap", r.max_wall_overlap},
      {"mean_links_requested", r.mean_links_requested},
      {"interaction_range", r.interaction_range},
      {"links", r.links},
      {"mean_links", r.mean_links},
      {"fabric", fabric},
      {"isotropy", r.isotropy},
      {"radius_histogram", radii},
      {"orientation_histogram", orientation},
      {"compacity_profile", profileJson(r.compacity_profile)},
      {"generation_seconds", r.generation_seconds},
      {"relaxation_iterations", r.relaxation_iterations},
  };
}

}  // namespace demcrete
