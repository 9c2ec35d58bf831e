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

using Drive = AxisGoal::Drive;

bool confining(const AxisGoal& g) { return g.drive == Drive::stress || g.drive == Drive::hold; }

// every plate to one stress target
bool hydrostatic(const Stage& s) {
  return s.axial.drive == Drive::stress && s.lateral[0].drive == Drive::stress &&
         s.lateral[1].drive == Drive::stress && s.lateral[0].stress == s.axial.stress &&
         s.lateral[1].stress == s.axial.stress;
}

// platens driven (a strain rate, or a stress of their own) while the lateral plates hold a
// stress or are removed
bool loadingCandidate(const Stage& s) {
  for (const AxisGoal& g : s.lateral)
    if (!confining(g) && g.drive != Drive::removed) return false;
  return (s.axial.drive == Drive::strainRate || s.axial.drive == Drive::stress) && !hydrostatic(s);
}

// the axial strain the stage went through
double axialStrainOf(const RunLog& log, const StageLog& s) {
  return std::abs(log.rows[s.firstRow + s.rows - 1].strain[0] - s.start.strain[0]);
}

// E, nu over the stage's rows before its peak whose axial strain increment is within
// (0, limit] and whose load is under half the peak: the load (q from the stage's start)
// against the interior strain
void fitModulus(const RunLog& log, const StageLog& stage, double limit, double sense,
                TestResults& r) {
  const MacroState& first = log.rows[stage.firstRow];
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
  const std::size_t n = std::min(log.stages.size(), protocol.stages.size());
  // the loading stage: of the candidates, the one that strained the sample most (not a
  // seating stage before it, nor a stage that sets one lateral stress after another)
  double most = -1;
  for (std::size_t k = 0; k < n; ++k)
    if (loadingCandidate(protocol.stages[k]) && log.stages[k].rows > 0 &&
        axialStrainOf(log, log.stages[k]) > most) {
      most = axialStrainOf(log, log.stages[k]);
      r.loadingStage = k;
    }
  if (r.loadingStage) {
    const Stage& stage = protocol.stages[*r.loadingStage];
    const StageLog& run = log.stages[*r.loadingStage];
    const double sense = run.sense;
    fitModulus(log, run, protocol.config.modulus_strain, sense, r);
    fitPeak(log, run, sense, r);
    const bool removed =
        stage.lateral[0].drive == Drive::removed && stage.lateral[1].drive == Drive::removed;
    if (removed && sense > 0) r.sigma_c = r.peak_s1;
    if (removed && sense < 0 && r.peak_s1) r.sigma_t = -*r.peak_s1;
    if (confining(stage.lateral[0]) && confining(stage.lateral[1])) {
      // the lateral stress the stage holds: its targets (a held one: where it started)
      auto held = [&](int d) {
        const AxisGoal& g = stage.lateral[d];
        return g.drive == Drive::stress ? g.stress : run.start.stress[d + 1];
      };
      r.confinement = stage.lateralShared && stage.lateral[0].drive == Drive::stress
                          ? stage.lateral[0].stress
                          : 0.5 * (held(0) + held(1));
      if (sense > 0) {
        const MacroState* top = nullptr;
        for (std::size_t k = run.firstRow; k < run.firstRow + run.rows; ++k)
          if (!top || log.rows[k].ev > top->ev) top = &log.rows[k];
        r.transition_found = top != &log.rows[run.firstRow + run.rows - 1];
        r.transition_p = top->p;
        r.transition_q = top->q;
        r.transition_ev = top->ev;
        r.transition_eps1 = top->strain[0];
      }
    }
    return r;
  }
  // the hydrostatic results where the test's highest p is reached on a hydrostatic stage
  // (within the stress tolerance: a rest after it may creep a little higher), not, say, on
  // the oedometric loading after a hydrostatic seating
  double highest = 0;
  for (const MacroState& m : log.rows) highest = std::max(highest, m.p);
  for (std::size_t k = 0; k < n; ++k) {
    const StageLog& run = log.stages[k];
    if (!hydrostatic(protocol.stages[k]) || run.rows == 0) continue;
    const MacroState& last = log.rows[run.firstRow + run.rows - 1];
    if (!r.p_reached || last.p > *r.p_reached) {
      r.p_reached = last.p;
      r.ev_at_p_reached = last.ev;
      r.hydrostaticStage = k;
    }
  }
  if (r.p_reached && *r.p_reached < (1 - protocol.config.stress_tolerance) * highest) {
    r.p_reached.reset();
    r.ev_at_p_reached.reset();
    r.hydrostaticStage.reset();
  }
  return r;
}

}  // namespace demcrete
