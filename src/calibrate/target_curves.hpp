#pragma once
// Curves a calibration compares: CSV tables with a header line (../shared/reference/README.md
// format, or a run's curve.csv), the loading branch of a hydrostatic curve and its error
// against another, and the contraction-dilatancy transition of a triaxial curve.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace demcrete {

// a numeric CSV: lines starting with # and blank lines are skipped; the first other line
// names the columns; a column whose first value is a word (a run's stage) is left out
struct CurveTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  bool has(std::string_view column) const;
  std::vector<double> column(std::string_view name) const;  // throws when absent
};

// a ConfigError naming the file and line when it is not a numeric CSV with a header
CurveTable readCurveTable(const std::filesystem::path& file);

// mean stress p against volumetric strain ev, up to the highest p (the loading branch)
struct HydrostaticCurve {
  std::vector<double> ev, p;
};
HydrostaticCurve hydrostaticLoading(const CurveTable& t);  // columns ev, p

// The error of `model` against `target`: at each target point (ev_i, p_i), the model's
// pressure at ev_i (linear between its points; beyond its last point, its last pressure),
// RMS over the points, over the target's highest pressure. 0 when the curves agree.
double hydrostaticRmsError(const HydrostaticCurve& target, const HydrostaticCurve& model);

// the terms of that error, one per target point: their norm is the RMS error
std::vector<double> hydrostaticResiduals(const HydrostaticCurve& target,
                                         const HydrostaticCurve& model);

// the model's mean pressure at the target's points: the scalar a sensitivity reads
double meanPressureAt(const HydrostaticCurve& target, const HydrostaticCurve& model);

// A triaxial curve (columns eps1, eps2, s1, confinement; cylindrical: ev = eps1 + 2 eps2,
// p = (s1 + 2 s3) / 3, q = s1 - s3). The deviatoric phase starts at the first row whose
// confinement is within 1 % of the highest; the transition is where ev is highest in it
// (SPEC section 9), `found` when ev falls after it.
struct Transition {
  bool found = false;
  double confinement = 0;  // [Pa]
  double p = 0, q = 0;     // [Pa]
  double ev = 0, eps1 = 0;
  double deviatoricStrain = 0;  // the axial strain the deviatoric phase spans
};
Transition triaxialTransition(const CurveTable& t);

}  // namespace demcrete
