#include "protocol/analysis.hpp"

#include <cmath>

namespace demcrete {

std::optional<double> slope(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  if (n < 3) return std::nullopt;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= double(n);
  my /= double(n);
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (!(sxx > 0)) return std::nullopt;
  return sxy / sxx;
}

namespace {

const StageLog* stageNamed(const RunLog& log, const std::string& name) {
  for (const StageLog& s : log.stages)
    if (s.name == name) return &s;
  return nullptr;
}

// E, nu over the stage's rows before its peak whose axial strain increment is within
// (0, limit] and whose load is under half the peak: the load (q from the stage's start)
// against the interior strain
void fitModulus(const RunLog& log, const StageLog& stage, double limit, TestResults& r) {
  const MacroState& first = log.rows[stage.firstRow];
  const double sense = stage.name == "tension" ? -1.0 : 1.0;
  double peak = 0;
  std::size_t peakRow = stage.firstRow;
  for (std::size_t k = stage.firstRow; k < stage.firstRow + stage.rows; ++k)
    if (sense * (log.rows[k].q - first.q) > peak) {
      peak = sense * (log.rows[k].q - first.q);
      peakRow = k;
    }
  std::vector<double> e1, e1p, lateral, load;
  for (std::size_t k = stage.firstRow; k < peakRow; ++k) {
    const MacroState& m = log.rows[k];
    const double de = m.strain[0] - first.strain[0];
    if (std::abs(de) > limit || de == 0 || sense * (m.q - first.q) > 0.5 * peak) continue;
    e1.push_back(m.interiorStrain[0] - first.interiorStrain[0]);
    e1p.push_back(de);
    lateral.push_back(0.5 * (m.interiorStrain[1] + m.interiorStrain[2] - first.interiorStrain[1] -
                             first.interiorStrain[2]));
    load.push_back(m.q - first.q);
  }
  r.young = slope(e1, load);
  r.youngPlatens = slope(e1p, load);
  if (const auto s = slope(e1, lateral)) r.poisson = -*s;
  r.modulusBasis =
      "interior strain (affine fit of the spheres far from the plates), loading-stage rows "
      "before the peak with axial platen strain <= modulus_strain and load <= half the peak; "
      "young_platens: the same rows against the platen strain";
}

void fitPeak(const RunLog& log, const StageLog& stage, double sense, TestResults& r) {
  const MacroState* best = nullptr;
  for (std::size_t k = stage.firstRow; k < stage.firstRow + stage.rows; ++k)
    if (!best || sense * log.rows[k].q > sense * best->q) best = &log.rows[k];
  if (!best) return;
  r.peak_found = best != &log.rows[stage.firstRow + stage.rows - 1];
  r.peak_s1 = best->stress[0];
  r.peak_q = best->q;
  r.eps1_at_peak = best->strain[0];
}

}  // namespace

TestResults analyse(const Protocol& protocol, const RunLog& log) {
  TestResults r;
  const ProtocolConfig& c = protocol.config;
  if (c.type == "uniaxial-compression" || c.type == "uniaxial-tension" || c.type == "triaxial") {
    const std::string name = c.type == "uniaxial-compression"
                                 ? "compression"
                                 : (c.type == "uniaxial-tension" ? "tension" : "deviatoric");
    const StageLog* stage = stageNamed(log, name);
    if (!stage || stage->rows == 0) return r;
    const double sense = c.type == "uniaxial-tension" ? -1.0 : 1.0;
    fitModulus(log, *stage, c.modulus_strain, r);
    fitPeak(log, *stage, sense, r);
    if (c.type == "uniaxial-compression") r.sigma_c = r.peak_s1;
    if (c.type == "uniaxial-tension" && r.peak_s1) r.sigma_t = -*r.peak_s1;
    if (c.type == "triaxial") {
      r.confinement = c.confinement;
      const MacroState* most = nullptr;
      for (std::size_t k = stage->firstRow; k < stage->firstRow + stage->rows; ++k)
        if (!most || log.rows[k].ev > most->ev) most = &log.rows[k];
      r.transition_found = most != &log.rows[stage->firstRow + stage->rows - 1];
      r.transition_p = most->p;
      r.transition_q = most->q;
      r.transition_ev = most->ev;
      r.transition_eps1 = most->strain[0];
    }
  }
  if (c.type == "hydrostatic") {
    const StageLog* stage = stageNamed(log, "hydrostatic");
    if (stage && stage->rows > 0) {
      const MacroState& last = log.rows[stage->firstRow + stage->rows - 1];
      r.p_reached = last.p;
      r.ev_at_p_reached = last.ev;
    }
  }
  return r;
}

}  // namespace demcrete
