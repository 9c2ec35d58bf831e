#include "calibrate/optimiser.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <map>

#include <nlopt.hpp>

namespace demcrete {

namespace {

// the forward step of the Jacobian, in unit coordinates (backward at the upper bound)
constexpr double jacobianStep = 0.05;
// the ridge added to J^T J, relative to its mean diagonal: keeps R invertible when a
// parameter barely moves the residuals
constexpr double ridge = 1e-3;
// BOBYQA stops once a step moves every whitened coordinate by less than this (residual
// units: 1e-4 is a hundredth of a percent)
constexpr double whitenedTolerance = 1e-4;

// at most this many Gauss-Newton steps before BOBYQA, each at most this long in unit
// coordinates (4 Jacobian steps: the linear model is not trusted much farther)
constexpr int secantSteps = 6;
constexpr double maxSecantStep = 0.2;

using Matrix = std::vector<std::vector<double>>;  // row-major, n x n with n <= 5

// J^T J plus the ridge, from jt (row i: d r / d u_i)
Matrix normalMatrix(const Matrix& jt) {
  const std::size_t n = jt.size();
  Matrix a(n, std::vector<double>(n, 0.0));
  double trace = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      for (std::size_t k = 0; k < jt[i].size(); ++k) a[i][j] += jt[i][k] * jt[j][k];
      if (i == j) trace += a[i][i];
    }
  const double shift = ridge * std::max(trace / double(n), 1e-12);
  for (std::size_t i = 0; i < n; ++i) a[i][i] += shift;
  return a;
}

// Cholesky factor R (upper) of the symmetric positive definite A = R^T R; written out here
// because n is at most 5 (a linear-algebra dependency for it would outweigh its use)
Matrix cholesky(const Matrix& a) {
  const std::size_t n = a.size();
  Matrix r(n, std::vector<double>(n, 0.0));
  for (std::size_t j = 0; j < n; ++j) {
    double d = a[j][j];
    for (std::size_t k = 0; k < j; ++k) d -= r[k][j] * r[k][j];
    r[j][j] = std::sqrt(std::max(d, 1e-300));
    for (std::size_t i = j + 1; i < n; ++i) {
      double s = a[j][i];
      for (std::size_t k = 0; k < j; ++k) s -= r[k][j] * r[k][i];
      r[j][i] = s / r[j][j];
    }
  }
  return r;
}

// x = R^-1 y for upper-triangular R
std::vector<double> solveUpper(const Matrix& r, const std::vector<double>& y) {
  const std::size_t n = r.size();
  std::vector<double> x(n);
  for (std::size_t i = n; i-- > 0;) {
    double s = y[i];
    for (std::size_t k = i + 1; k < n; ++k) s -= r[i][k] * x[k];
    x[i] = s / r[i][i];
  }
  return x;
}

// x = R^-T y for upper-triangular R (R^T is lower triangular)
std::vector<double> solveUpperTransposed(const Matrix& r, const std::vector<double>& y) {
  const std::size_t n = r.size();
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    double s = y[i];
    for (std::size_t k = 0; k < i; ++k) s -= r[k][i] * x[k];
    x[i] = s / r[i][i];
  }
  return x;
}

double squaredNorm(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return s;
}

struct Search {
  const std::vector<FreeParameter>* free;
  const Residuals* residuals;
  int maxEvaluations;
  int evaluations = 0;
  std::vector<double> best;
  double bestValue = HUGE_VAL;
  bool stopped = false;
  std::map<std::vector<double>, std::vector<double>> seen;  // BOBYQA starts where we did

  // the residuals at unit point u; records the best
  std::vector<double> at(const std::vector<double>& u) {
    if (const auto it = seen.find(u); it != seen.end()) return it->second;
    std::vector<double> values(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) values[i] = fromUnit((*free)[i], u[i]);
    bool stop = false;
    std::vector<double> r = (*residuals)(values, stop);
    ++evaluations;
    const double f = squaredNorm(r);
    // the best is the least |r|^2, or the point that met the targets (a smaller sum can
    // miss one)
    if ((f < bestValue && !stopped) || (stop && !stopped)) {
      bestValue = f;
      best = values;
    }
    stopped = stopped || stop;
    seen[u] = r;
    return r;
  }
};

struct Whitened {
  Search* search;
  nlopt::opt* opt;
  std::vector<double> u0;
  Matrix r;
  std::exception_ptr error;  // what the residuals threw: NLopt would swallow it
};

double whitenedObjective(unsigned n, const double* y, double*, void* data) {
  Whitened& w = *static_cast<Whitened*>(data);
  const std::vector<double> du = solveUpper(w.r, std::vector<double>(y, y + n));
  std::vector<double> u(n);
  for (unsigned i = 0; i < n; ++i) u[i] = std::clamp(w.u0[i] + du[i], 0.0, 1.0);
  double f = HUGE_VAL;
  try {
    f = squaredNorm(w.search->at(u));
  } catch (...) {
    w.error = std::current_exception();
    w.opt->force_stop();
    return f;
  }
  if (w.search->stopped || w.search->evaluations >= w.search->maxEvaluations) w.opt->force_stop();
  return f;
}

}  // namespace

void secantUpdate(std::vector<std::vector<double>>& jt, const std::vector<double>& du,
                  const std::vector<double>& dr) {
  double length = 0;
  for (double d : du) length += d * d;
  if (!(length > 0)) return;
  // J du before the update, for every residual: then J += (dr - J du) du^T / |du|^2
  std::vector<double> predicted(dr.size(), 0.0);
  for (std::size_t m = 0; m < dr.size(); ++m)
    for (std::size_t j = 0; j < du.size(); ++j) predicted[m] += jt[j][m] * du[j];
  for (std::size_t i = 0; i < du.size(); ++i)
    for (std::size_t m = 0; m < dr.size(); ++m) jt[i][m] += (dr[m] - predicted[m]) * du[i] / length;
}

double toUnit(const FreeParameter& p, double value) {
  const double u = p.logScale ? std::log(value / p.lower) / std::log(p.upper / p.lower)
                              : (value - p.lower) / (p.upper - p.lower);
  return std::clamp(u, 0.0, 1.0);
}

double fromUnit(const FreeParameter& p, double u) {
  u = std::clamp(u, 0.0, 1.0);
  return p.logScale ? p.lower * std::pow(p.upper / p.lower, u) : p.lower + u * (p.upper - p.lower);
}

MinimiseResult minimise(const std::vector<FreeParameter>& free, const std::vector<double>& start,
                        int maxEvaluations, const Residuals& residuals) {
  const std::size_t n = free.size();
  Search search{&free, &residuals, maxEvaluations, 0, {}, HUGE_VAL, false, {}};
  MinimiseResult result;
  auto finish = [&](std::string why) {
    result.best = search.best;
    result.objective = search.bestValue;
    result.evaluations = search.evaluations;
    result.stoppedBy = search.stopped ? "every target met within the tolerance" : std::move(why);
    return result;
  };
  std::vector<double> u0(n);
  for (std::size_t i = 0; i < n; ++i) u0[i] = toUnit(free[i], start[i]);

  // 1. the residuals at the start and the Jacobian by forward steps
  const std::vector<double> r0 = search.at(u0);
  if (search.stopped) return finish("");
  Matrix jt(n);  // row i: d r / d u_i
  for (std::size_t i = 0; i < n; ++i) {
    if (search.evaluations >= maxEvaluations) return finish("max_evaluations reached");
    std::vector<double> u = u0;
    const double h = u0[i] + jacobianStep <= 1.0 ? jacobianStep : -jacobianStep;
    u[i] += h;
    const std::vector<double> ri = search.at(u);
    if (search.stopped) return finish("");
    jt[i].resize(r0.size());
    for (std::size_t k = 0; k < r0.size(); ++k) jt[i][k] = (ri[k] - r0[k]) / h;
  }

  // 2. damped Gauss-Newton steps on the linear model, J updated by Broyden's rank-one
  // secant after each, while each step at least halves the objective
  std::vector<double> u = u0, r = r0;
  for (int k = 0; k < secantSteps; ++k) {
    if (search.evaluations >= maxEvaluations) return finish("max_evaluations reached");
    const Matrix factor = cholesky(normalMatrix(jt));
    std::vector<double> gradient(n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t m = 0; m < r.size(); ++m) gradient[i] += jt[i][m] * r[m];
    std::vector<double> step = solveUpper(factor, solveUpperTransposed(factor, gradient));
    double longest = 0;
    for (double d : step) longest = std::max(longest, std::abs(d));
    const double scale = longest > maxSecantStep ? maxSecantStep / longest : 1.0;
    std::vector<double> next(n), du(n);
    double length = 0;
    for (std::size_t i = 0; i < n; ++i) {
      next[i] = std::clamp(u[i] - scale * step[i], 0.0, 1.0);
      du[i] = next[i] - u[i];
      length += du[i] * du[i];
    }
    if (length < whitenedTolerance * whitenedTolerance) break;
    const std::vector<double> rn = search.at(next);
    if (search.stopped) return finish("");
    std::vector<double> dr(r.size());
    for (std::size_t m = 0; m < r.size(); ++m) dr[m] = rn[m] - r[m];
    secantUpdate(jt, du, dr);
    const double before = squaredNorm(r), after = squaredNorm(rn);
    if (after < before) {
      u = next;
      r = rn;
    }
    if (!(after < 0.5 * before)) break;
  }

  // 3. BOBYQA in y = R (u - u*), from y = 0 at the best point so far
  Whitened w{&search, nullptr, u, cholesky(normalMatrix(jt)), nullptr};
  // bounds of y: wide enough to reach every corner of the unit box from uc (u clamped)
  std::vector<double> lower(n), upper(n);
  double narrowest = HUGE_VAL;
  for (std::size_t i = 0; i < n; ++i) {
    double reach = 0;
    for (std::size_t j = i; j < n; ++j) reach += std::abs(w.r[i][j]);
    lower[i] = -reach;
    upper[i] = reach;
    narrowest = std::min(narrowest, reach);
  }
  if (search.evaluations >= maxEvaluations) return finish("max_evaluations reached");
  nlopt::opt opt(nlopt::LN_BOBYQA, unsigned(n));
  w.opt = &opt;
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_min_objective(whitenedObjective, &w);
  opt.set_maxeval(maxEvaluations - search.evaluations);
  opt.set_xtol_abs(whitenedTolerance);
  // the minimum is about |r| away in y: a first step of half that, inside the bounds
  const double widest = 0.25 * narrowest;
  opt.set_initial_step(std::clamp(0.5 * std::sqrt(squaredNorm(r)),
                                  std::min(10 * whitenedTolerance, widest), widest));
  std::vector<double> y(n, 0.0);
  double f = 0;
  std::string why;
  try {
    switch (opt.optimize(y, f)) {
      case nlopt::MAXEVAL_REACHED: why = "max_evaluations reached"; break;
      case nlopt::XTOL_REACHED: why = "the steps became smaller than the tolerance"; break;
      default: why = "the optimiser converged"; break;
    }
  } catch (const nlopt::forced_stop&) {
    why = "max_evaluations reached";
  } catch (const std::exception& e) {
    why = std::string("the optimiser stopped: ") + e.what();
  }
  if (w.error) std::rethrow_exception(w.error);
  return finish(why);
}

}  // namespace demcrete
