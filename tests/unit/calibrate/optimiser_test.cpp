// The bounded least-squares search: unit coordinates, convergence on residuals whose zero
// is known (coupled as the strength targets are), bounds held, the stop flag, and the same
// points for the same residuals.
#include <gtest/gtest.h>

#include <cmath>

#include "calibrate/optimiser.hpp"

namespace demcrete {
namespace {

TEST(Optimiser, UnitCoordinatesRoundTrip) {
  const FreeParameter logP{"alpha", 0.1, 10, true}, linP{"friction_angle_link", 5, 60, false};
  EXPECT_DOUBLE_EQ(toUnit(logP, 1.0), 0.5);  // the geometric middle
  EXPECT_DOUBLE_EQ(toUnit(linP, 32.5), 0.5);
  EXPECT_NEAR(fromUnit(logP, toUnit(logP, 2.7)), 2.7, 1e-12);
  EXPECT_NEAR(fromUnit(linP, toUnit(linP, 17.0)), 17.0, 1e-12);
  EXPECT_DOUBLE_EQ(toUnit(logP, 100.0), 1.0);  // clamped
}

// two targets that both rise with both parameters, as sigma_t and sigma_c do with T and C:
// v1 = a^0.7 b^0.3, v2 = a^0.45 b^0.55, targets at a = 9, b = 4
std::vector<double> coupled(const std::vector<double>& v) {
  auto model = [](double a, double b) {
    return std::pair{std::pow(a, 0.7) * std::pow(b, 0.3), std::pow(a, 0.45) * std::pow(b, 0.55)};
  };
  const auto [t1, t2] = model(9e6, 4e6);
  const auto [m1, m2] = model(v[0], v[1]);
  return {m1 / t1 - 1, m2 / t2 - 1};
}

TEST(Optimiser, SecantUpdateMeetsTheSecantCondition) {
  // J (2 residuals x 2 parameters), stored as jt[i][m] = d r_m / d u_i
  std::vector<std::vector<double>> jt{{1.0, 2.0}, {3.0, -1.0}};
  const std::vector<double> du{0.3, -0.2}, dr{0.5, 0.7};
  const std::vector<double> across{0.2, 0.3};  // orthogonal to du
  auto apply = [&](const std::vector<double>& v) {
    return std::vector<double>{jt[0][0] * v[0] + jt[1][0] * v[1],
                               jt[0][1] * v[0] + jt[1][1] * v[1]};
  };
  const std::vector<double> acrossBefore = apply(across);
  secantUpdate(jt, du, dr);
  const std::vector<double> along = apply(du), acrossAfter = apply(across);
  EXPECT_NEAR(along[0], dr[0], 1e-14);
  EXPECT_NEAR(along[1], dr[1], 1e-14);
  EXPECT_NEAR(acrossAfter[0], acrossBefore[0], 1e-14);
  EXPECT_NEAR(acrossAfter[1], acrossBefore[1], 1e-14);
}

TEST(Optimiser, ALinearModelIsSolvedByGaussNewtonSteps) {
  // residuals linear in the unit coordinates: the start, 2 Jacobian steps, and two
  // Gauss-Newton steps (the ridge leaves a thousandth of the residuals after the first)
  const std::vector<FreeParameter> free{{"zeta1", 0.01, 1, false}, {"zeta3", 0.01, 1.5, false}};
  int calls = 0;
  const MinimiseResult r =
      minimise(free, {0.5, 0.5}, 20, [&](const std::vector<double>& v, bool& stop) {
        ++calls;
        const std::vector<double> res{2 * v[0] + v[1] - 1.0, v[0] - 3 * v[1] + 0.5};
        stop = std::abs(res[0]) < 1e-5 && std::abs(res[1]) < 1e-5;
        return res;
      });
  EXPECT_EQ(calls, 5);
  // 2 v0 + v1 = 1 and v0 - 3 v1 = -0.5: v1 = 2 / 7, v0 = 2.5 / 7
  EXPECT_NEAR(r.best[0], 2.5 / 7, 1e-5);
  EXPECT_NEAR(r.best[1], 2.0 / 7, 1e-5);
}

TEST(Optimiser, AnInsensitiveParameterAndAThrowingModel) {
  // the second parameter does nothing: the ridge keeps the search defined
  const std::vector<FreeParameter> free{{"alpha", 0.1, 10, true}, {"beta", 0.02, 1.5, true}};
  const MinimiseResult r = minimise(free, {1.0, 0.25}, 30, [](const std::vector<double>& v, bool&) {
    return std::vector<double>{std::log(v[0] / 2.0)};
  });
  EXPECT_NEAR(r.best[0], 2.0, 2e-3);
  EXPECT_TRUE(std::isfinite(r.objective));
  // an error in the model reaches the caller, in every phase of the search
  for (int failAt : {1, 3, 6}) {
    int calls = 0;
    EXPECT_THROW(minimise(free, {1.0, 0.25}, 30,
                          [&](const std::vector<double>& v, bool&) {
                            if (++calls == failAt) throw std::runtime_error("run failed");
                            return std::vector<double>{std::log(v[0] / 2.0), std::log(v[1] / 0.5)};
                          }),
                 std::runtime_error)
        << failAt;
  }
}

TEST(Optimiser, SolvesCoupledTargetsInAFewSteps) {
  const std::vector<FreeParameter> free{{"tensile_strength", 0.2e6, 100e6, true},
                                        {"cohesion", 0.2e6, 100e6, true}};
  int calls = 0;
  const MinimiseResult r =
      minimise(free, {6e6, 6e6}, 40, [&](const std::vector<double>& v, bool& stop) {
        ++calls;
        for (std::size_t i = 0; i < v.size(); ++i) {
          EXPECT_GE(v[i], free[i].lower);
          EXPECT_LE(v[i], free[i].upper);
        }
        const std::vector<double> res = coupled(v);
        stop = std::abs(res[0]) < 1e-3 && std::abs(res[1]) < 1e-3;
        return res;
      });
  EXPECT_EQ(r.stoppedBy, "every target met within the tolerance");
  EXPECT_NEAR(r.best[0] / 9e6, 1.0, 5e-3);
  EXPECT_NEAR(r.best[1] / 4e6, 1.0, 5e-3);
  EXPECT_LE(calls, 12);  // 3 for the Jacobian and a few trust-region steps
}

TEST(Optimiser, OneParameterAndABoundMinimum) {
  const std::vector<FreeParameter> free{{"lambda", 1, 20, true}};
  // the residual falls over the whole range: the least is at the upper bound
  const MinimiseResult r = minimise(free, {5.0}, 60, [](const std::vector<double>& v, bool&) {
    return std::vector<double>{30.0 - v[0]};
  });
  EXPECT_NEAR(r.best[0], 20.0, 1e-2);
}

TEST(Optimiser, StopsWhenTold) {
  const std::vector<FreeParameter> free{{"alpha", 0.1, 10, true}, {"beta", 0.02, 1.5, true}};
  int calls = 0;
  const MinimiseResult r =
      minimise(free, {1.0, 0.25}, 50, [&](const std::vector<double>&, bool& stop) {
        stop = ++calls == 2;
        return std::vector<double>{double(10 - calls)};
      });
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(r.stoppedBy, "every target met within the tolerance");
  EXPECT_DOUBLE_EQ(r.objective, 64.0);
}

TEST(Optimiser, KeepsToMaxEvaluations) {
  const std::vector<FreeParameter> free{{"alpha", 0.1, 10, true}, {"beta", 0.02, 1.5, true}};
  int calls = 0;
  minimise(free, {1.0, 0.25}, 7, [&](const std::vector<double>& v, bool&) {
    ++calls;
    return std::vector<double>{std::sin(7 * v[0]) + v[1], std::cos(3 * v[1])};
  });
  EXPECT_LE(calls, 7);
}

TEST(Optimiser, SameResidualsSamePoints) {
  const std::vector<FreeParameter> free{{"tensile_strength", 0.2e6, 100e6, true},
                                        {"cohesion", 0.2e6, 100e6, true}};
  auto path = [&] {
    std::vector<double> points;
    minimise(free, {3e6, 20e6}, 30, [&](const std::vector<double>& v, bool&) {
      points.insert(points.end(), v.begin(), v.end());
      return coupled(v);
    });
    return points;
  };
  EXPECT_EQ(path(), path());
}

}  // namespace
}  // namespace demcrete
