#include "calibrate/target_curves.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "setup/config_reader.hpp"

namespace demcrete {

namespace {

std::string trimmed(std::string s) {
  s.erase(0, s.find_first_not_of(" \t\r"));
  s.erase(s.find_last_not_of(" \t\r") + 1);
  return s;
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at >= x.back()) return y.back();
  if (at <= x.front()) return y.front();
  const auto it = std::upper_bound(x.begin(), x.end(), at);
  const std::size_t k = std::size_t(it - x.begin());
  const double w = (at - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] + w * (y[k] - y[k - 1]);
}

// the points of a curve whose ev rises above every earlier one: ev strictly increasing
HydrostaticCurve monotone(const HydrostaticCurve& c) {
  HydrostaticCurve m;
  for (std::size_t i = 0; i < c.ev.size(); ++i)
    if (m.ev.empty() || c.ev[i] > m.ev.back()) {
      m.ev.push_back(c.ev[i]);
      m.p.push_back(c.p[i]);
    }
  return m;
}

}  // namespace

bool CurveTable::has(std::string_view name) const {
  return std::find(columns.begin(), columns.end(), name) != columns.end();
}

std::vector<double> CurveTable::column(std::string_view name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end())
    throw ConfigError(
        fmt::format("curve: no column \"{}\"; its columns: {}", name, fmt::join(columns, ",")));
  const std::size_t k = std::size_t(it - columns.begin());
  std::vector<double> v;
  v.reserve(rows.size());
  for (const auto& r : rows) v.push_back(r[k]);
  return v;
}

CurveTable readCurveTable(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(fmt::format("curve \"{}\": cannot be read", file.string()));
  CurveTable t;
  std::vector<std::string> header;
  std::vector<bool> text;  // a text column (a run's stage): left out
  std::string line;
  int number = 0;
  auto parse = [](const std::string& c, double& v) {
    std::size_t used = 0;
    try {
      v = std::stod(c, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    return used == c.size() && std::isfinite(v);
  };
  while (std::getline(in, line)) {
    ++number;
    line = trimmed(line);
    if (line.empty() || line[0] == '#') continue;
    std::stringstream fields(line);
    std::vector<std::string> cells;
    for (std::string c; std::getline(fields, c, ',');) cells.push_back(trimmed(c));
    if (header.empty()) {
      header = cells;
      continue;
    }
    if (cells.size() != header.size())
      throw ConfigError(fmt::format("curve \"{}\" line {}: {} values; allowed: {} (the header's)",
                                    file.string(), number, cells.size(), header.size()));
    if (text.empty()) {
      for (std::size_t k = 0; k < cells.size(); ++k) {
        double v = 0;
        text.push_back(!parse(cells[k], v) && !cells[k].empty() &&
                       std::isalpha(static_cast<unsigned char>(cells[k][0])) && cells[k] != "nan" &&
                       cells[k] != "inf");
        if (!text.back()) t.columns.push_back(header[k]);
      }
    }
    std::vector<double> row;
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (text[k]) continue;
      double v = 0;
      if (!parse(cells[k], v))
        throw ConfigError(fmt::format("curve \"{}\" line {}: {} = \"{}\"; allowed: a finite number",
                                      file.string(), number, header[k], cells[k]));
      row.push_back(v);
    }
    t.rows.push_back(std::move(row));
  }
  if (t.columns.empty() || t.rows.size() < 2)
    throw ConfigError(
        fmt::format("curve \"{}\": {} data rows; allowed: a header line and at least 2 rows",
                    file.string(), t.rows.size()));
  return t;
}

HydrostaticCurve hydrostaticLoading(const CurveTable& t) {
  const std::vector<double> ev = t.column("ev"), p = t.column("p");
  const std::size_t top = std::size_t(std::max_element(p.begin(), p.end()) - p.begin());
  HydrostaticCurve c;
  c.ev.assign(ev.begin(), ev.begin() + std::ptrdiff_t(top) + 1);
  c.p.assign(p.begin(), p.begin() + std::ptrdiff_t(top) + 1);
  return c;
}

std::vector<double> hydrostaticResiduals(const HydrostaticCurve& target,
                                         const HydrostaticCurve& model) {
  const HydrostaticCurve m = monotone(model);
  std::vector<double> r(target.ev.size(),
                        1.0 / std::sqrt(double(std::max<std::size_t>(1, target.ev.size()))));
  if (target.p.empty() || m.ev.size() < 2) return r;  // no model curve: an RMS error of 1
  const double top = *std::max_element(target.p.begin(), target.p.end());
  const double scale = 1.0 / (top * std::sqrt(double(target.ev.size())));
  for (std::size_t i = 0; i < target.ev.size(); ++i)
    r[i] = (interpolate(m.ev, m.p, target.ev[i]) - target.p[i]) * scale;
  return r;
}

double hydrostaticRmsError(const HydrostaticCurve& target, const HydrostaticCurve& model) {
  double sum = 0;
  for (double x : hydrostaticResiduals(target, model)) sum += x * x;
  return std::sqrt(sum);
}

double meanPressureAt(const HydrostaticCurve& target, const HydrostaticCurve& model) {
  const HydrostaticCurve m = monotone(model);
  if (target.ev.empty() || m.ev.size() < 2) return 0;
  double sum = 0;
  for (double ev : target.ev) sum += interpolate(m.ev, m.p, ev);
  return sum / double(target.ev.size());
}

Transition triaxialTransition(const CurveTable& t) {
  const std::vector<double> eps1 = t.column("eps1"), eps2 = t.column("eps2"), s1 = t.column("s1"),
                            conf = t.column("confinement");
  Transition r;
  r.confinement = *std::max_element(conf.begin(), conf.end());
  // with no confinement >= 0 no row would start the deviatoric phase (found by fuzzing)
  if (!(r.confinement >= 0))
    throw ConfigError(fmt::format(
        "triaxial curve: its highest confinement is {} Pa; allowed: >= 0 (compression positive)",
        r.confinement));
  std::size_t first = 0;
  while (first < conf.size() && conf[first] < 0.99 * r.confinement) ++first;
  std::size_t most = first;
  for (std::size_t k = first; k < eps1.size(); ++k)
    if (eps1[k] + 2 * eps2[k] > eps1[most] + 2 * eps2[most]) most = k;
  r.found = most + 1 < eps1.size();
  r.ev = eps1[most] + 2 * eps2[most];
  r.eps1 = eps1[most];
  r.q = s1[most] - conf[most];
  r.p = (s1[most] + 2 * conf[most]) / 3;
  r.deviatoricStrain = eps1.back() - eps1[first];
  return r;
}

}  // namespace demcrete
