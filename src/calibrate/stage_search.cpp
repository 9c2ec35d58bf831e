#include "calibrate/stage_search.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/printf.h>
#include <fmt/ranges.h>

#include "calibrate/calibration_stages.hpp"
#include "calibrate/optimiser.hpp"
#include "calibrate/parameters.hpp"

namespace demcrete {

using Json = nlohmann::ordered_json;

std::string quantityText(const std::string& name, double v) {
  if (name == "young") return fmt::format("{:.3f} GPa", v / 1e9);
  if (name == "poisson") return fmt::format("{:.4f}", v);
  if (name == "hydrostatic_rms") return fmt::format("{:.2f} %", 100 * v);
  if (name == "transition_eps1") return fmt::format("{:.3f} %", 100 * v);
  return fmt::format("{:.3f} MPa", v / 1e6);
}

std::string parameterText(const std::string& key, double v) {
  if (key == "tensile_strength" || key == "cohesion") return fmt::format("{:.4g} MPa", v / 1e6);
  return fmt::format("{:.4g}", v);
}

Json numbersJson(const std::map<std::string, double>& m) {
  Json j = Json::object();
  for (const auto& [k, v] : m) j[k] = v;
  return j;
}

Json runStage(StageKind k, int pass, const CalibrationConfig& c, Evaluator& evaluator,
              Material& current, const MessageLog& log) {
  StageSettings joint;
  joint.maxEvaluations = 0;
  if (k == StageKind::joint) {
    for (StageKind part : {StageKind::elastic, StageKind::strength}) {
      const StageSettings& s = c.stages.at(part);
      joint.free.insert(joint.free.end(), s.free.begin(), s.free.end());
      joint.maxEvaluations = std::max(joint.maxEvaluations, s.maxEvaluations);
    }
  }
  const StageSettings& settings = k == StageKind::joint ? joint : c.stages.at(k);
  const std::vector<std::string> tests = stageTests(k, c.targets, pass);
  Json stage;
  stage["name"] = stageName(k);
  stage["pass"] = pass;
  Json free = Json::array(), bounds = Json::object();
  for (const FreeParameter& p : settings.free) {
    free.push_back(p.key);
    bounds[p.key] = {p.lower, p.upper};
  }
  stage["free"] = free;
  stage["bounds"] = bounds;
  if (tests.empty() || settings.free.empty()) {
    std::string why;
    switch (k) {
      case StageKind::elastic: why = "no young or poisson target"; break;
      case StageKind::strength: why = "no sigma_t or sigma_c target"; break;
      case StageKind::compaction:
        why = "no hydrostatic target curve ([targets] hydrostatic)";
        break;
      case StageKind::lambda: why = "no triaxial target curve ([targets] triaxial)"; break;
      case StageKind::joint: why = "no elastic or strength target"; break;
    }
    if (!tests.empty()) why = fmt::format("stages.{}.free is empty", stageName(k));
    stage["status"] = "skipped";
    stage["message"] = fmt::format("skipped: {}; its parameters keep their given values", why);
    log(fmt::sprintf("calibrate: %s stage %s", stageName(k),
                     stage["message"].get<std::string>().c_str()));
    return stage;
  }
  log(fmt::sprintf("calibrate: pass %d, %s stage: %zu parameter(s), tests %s", pass, stageName(k),
                   settings.free.size(), fmt::format("{}", fmt::join(tests, ", ")).c_str()));

  // after the first pass E and nu come from tests with damage, whose values scatter by about
  // 1 % from one point to the next: those passes stop at half the check tolerance
  const double tolerance = pass == 1 ? c.tolerance : std::max(c.tolerance, 0.5 * c.checkTolerance);
  stage["tolerance"] = tolerance;
  auto materialAt = [&](const std::vector<double>& values) {
    Material m = current;
    for (std::size_t i = 0; i < values.size(); ++i)
      parameterValue(m, settings.free[i].key) = values[i];
    return m;
  };
  auto evaluate = [&](const std::vector<Material>& points, std::vector<Score>& scores,
                      Json& records) {
    std::vector<Job> jobs;
    for (const Material& m : points)
      for (const std::string& t : tests) jobs.push_back({t, stageMaterial(k, m, pass)});
    std::vector<bool> cached;
    std::vector<std::string> folders;
    double wall = 0;
    const std::vector<TestOutcome> out = evaluator.run(jobs, cached, folders, wall);
    records = Json::array();
    scores.clear();
    for (std::size_t p = 0; p < points.size(); ++p) {
      std::map<std::string, TestOutcome> runs;
      Json where = Json::object(), slurmJobs = Json::object();
      bool fromCache = true;
      for (std::size_t t = 0; t < tests.size(); ++t) {
        const std::size_t i = p * tests.size() + t;
        runs[tests[t]] = out[i];
        where[jobs[i].test] = folders[i];
        if (!out[i].job.empty()) slurmJobs[jobs[i].test] = out[i].job;
        fromCache = fromCache && cached[i];
        if (!out[i].ok) log(fmt::sprintf("calibrate:   %s", out[i].error.c_str()));
      }
      scores.push_back(scoreStage(k, c.targets, runs, tolerance, c.curveTolerance));
      Json r;
      r["folders"] = where;
      if (!slurmJobs.empty()) r["jobs"] = slurmJobs;
      r["cached"] = fromCache;
      r["wall_s"] = fromCache ? 0.0 : wall;
      records.push_back(r);
    }
  };

  Json evaluations = Json::array();
  std::vector<double> start;
  for (const FreeParameter& p : settings.free) start.push_back(parameterValue(current, p.key));
  int bestIndex = -1;
  double bestObjective = HUGE_VAL;
  Score bestScore;
  const MinimiseResult result = minimise(
      settings.free, start, settings.maxEvaluations,
      [&](const std::vector<double>& values, bool& stop) {
        std::vector<Score> scores;
        Json records;
        evaluate({materialAt(values)}, scores, records);
        const Score& s = scores[0];
        // a start that does not run will not teach the search anything: say why and stop
        if (s.failed && evaluations.empty())
          throw std::runtime_error(fmt::format(
              "calibrate: the {} stage's first simulation failed (see its run.log in {})",
              stageName(k), records[0]["folders"].dump()));
        Json e;
        e["index"] = evaluations.size();
        Json params = Json::object(), vals = Json::object(), errs = Json::object();
        std::string line;
        for (std::size_t i = 0; i < values.size(); ++i) {
          params[settings.free[i].key] = values[i];
          line += fmt::format(" {} {}", settings.free[i].key,
                              parameterText(settings.free[i].key, values[i]));
        }
        line += "  ->";
        for (std::size_t i = 0; i < s.names.size(); ++i) {
          vals[s.names[i]] = s.values[i];
          errs[s.names[i]] = s.errors[i];
          if (!s.matched[i]) continue;
          line += s.names[i] == "hydrostatic_rms"
                      ? fmt::format(" RMS {:.2f} %", 100 * s.errors[i])
                      : fmt::format(" {} {} ({:+.2f} %)", s.names[i],
                                    quantityText(s.names[i], s.values[i]), 100 * s.errors[i]);
        }
        e["parameters"] = params;
        e["values"] = vals;
        e["errors"] = errs;
        e["objective"] = s.objective;
        e["cached"] = records[0]["cached"];
        e["wall_s"] = records[0]["wall_s"];
        e["folders"] = records[0]["folders"];
        if (records[0].contains("jobs")) e["jobs"] = records[0]["jobs"];
        if (s.objective < bestObjective) {
          bestObjective = s.objective;
          bestIndex = int(evaluations.size());
          bestScore = s;
        }
        log(fmt::sprintf("calibrate: %s %2zu/%d%s  objective %.3e  %s", stageName(k),
                         evaluations.size() + 1, settings.maxEvaluations, line.c_str(), s.objective,
                         e["cached"].get<bool>()
                             ? "[cached]"
                             : fmt::format("[{:.1f} s]", e["wall_s"].get<double>()).c_str()));
        evaluations.push_back(e);
        stop = s.met;
        return s.residuals;
      });
  current = materialAt(result.best);
  stage["status"] = "done";
  stage["message"] = fmt::format("{} after {} simulations", result.stoppedBy, evaluations.size());
  stage["targets"] = Json::array();
  for (std::size_t i = 0; i < bestScore.names.size(); ++i)
    if (bestScore.matched[i]) stage["targets"].push_back(bestScore.names[i]);
  stage["evaluations"] = evaluations;
  stage["best"] = bestIndex;
  Json calibrated = Json::object();
  for (const FreeParameter& p : settings.free) calibrated[p.key] = parameterValue(current, p.key);
  stage["result"] = calibrated;
  log(fmt::sprintf("calibrate: %s stage: %s", stageName(k),
                   stage["message"].get<std::string>().c_str()));

  // sensitivity: d ln(value) / d ln(parameter), one forward step per parameter (backward at
  // the upper bound), all in one parallel batch
  if (c.sensitivityStep > 0 && !bestScore.failed) {
    std::vector<Material> points;
    std::vector<double> logStep;
    for (const FreeParameter& p : settings.free) {
      const double v = parameterValue(current, p.key);
      double moved = v * (1 + c.sensitivityStep);
      if (moved > p.upper) moved = v * (1 - c.sensitivityStep);
      Material m = current;
      parameterValue(m, p.key) = moved;
      points.push_back(m);
      logStep.push_back(std::log(moved / v));
    }
    std::vector<Score> scores;
    Json records;
    evaluate(points, scores, records);
    Json matrix = Json::array();
    for (std::size_t i = 0; i < bestScore.sensitivityNames.size(); ++i) {
      Json row = Json::array();
      for (std::size_t j = 0; j < points.size(); ++j) {
        const double base = bestScore.sensitivity[i], moved = scores[j].sensitivity[i];
        const double d = (base > 0 && moved > 0) ? std::log(moved / base) / logStep[j] : NAN;
        row.push_back(std::isfinite(d) ? Json(d) : Json(nullptr));
      }
      matrix.push_back(row);
    }
    stage["sensitivity"] = {{"step", c.sensitivityStep},
                            {"parameters", free},
                            {"targets", bestScore.sensitivityNames},
                            {"matrix", matrix}};
  }
  return stage;
}

}  // namespace demcrete
