#include "setup/stage_table.hpp"

#include <cstdint>
#include <string>

#include <fmt/format.h>

#include "setup/config_reader.hpp"

namespace demcrete {

namespace {

using Drive = AxisGoal::Drive;

// the one kind of goal a goal table gives
const char* const goalKinds[] = {"fixed", "removed", "strain_rate", "stress", "hold", "ratio"};

void requireTrue(TableReader& r, const char* key) {
  if (!r.flag(key, true))
    throw ConfigError(fmt::format("{} = false: allowed: true (or leave the key out)", r.name(key)));
}

AxisGoal readGoal(const toml::table& t, const std::string& where, bool axial) {
  TableReader r(t, where);
  std::vector<std::string> kinds;
  for (const char* k : goalKinds)
    if (r.has(k)) kinds.push_back(k);
  if (kinds.empty() && !t.empty()) {
    // a misspelt kind: name it
    const auto first = t.begin();
    throw ConfigError(fmt::format(
        "{}.{} = {}: unknown key; allowed: exactly one of fixed = true, removed = true, "
        "strain_rate, stress (with stress_rate), hold = true, ratio",
        where, first->first.str(), describe(first->second)));
  }
  if (kinds.size() != 1)
    throw ConfigError(fmt::format(
        "{}: {}; allowed: exactly one of fixed = true, removed = true, strain_rate, stress "
        "(with stress_rate), hold = true, ratio",
        where, kinds.empty() ? "no goal" : fmt::format("{} together", fmt::join(kinds, " and "))));
  const std::string& kind = kinds[0];
  if (axial && kind == "ratio")
    throw ConfigError(fmt::format(
        "{} = {}: not on the axial goal; allowed there: fixed, removed, strain_rate, stress, "
        "hold",
        r.name(kind), describe(*t.get(kind))));
  AxisGoal g;
  if (kind == "fixed") {
    requireTrue(r, "fixed");
    g.drive = Drive::fixed;
  } else if (kind == "removed") {
    requireTrue(r, "removed");
    g.drive = Drive::removed;
  } else if (kind == "hold") {
    requireTrue(r, "hold");
    g.drive = Drive::hold;
  } else if (kind == "strain_rate") {
    g.drive = Drive::strainRate;
    g.strainRate = r.quantity("strain_rate", Dimension::rate, 0, anyFinite());
    if (g.strainRate == 0)
      throw ConfigError(
          fmt::format("{} = 0: allowed: a nonzero strain rate (fixed = true to "
                      "keep the plates put)",
                      r.name("strain_rate")));
  } else if (kind == "stress") {
    g.drive = Drive::stress;
    g.stress = r.quantity("stress", Dimension::stress, 0,
                          {[](double v) { return v >= 0; },
                           "a compressive stress >= 0 (the plates push on the sample; they "
                           "cannot pull)"});
    g.stressRate = r.quantity("stress_rate", Dimension::stressRate, defaultStressRate, positive());
  } else {
    g.drive = Drive::ratio;
    g.ratio = r.quantity("ratio", Dimension::none, 0, nonNegative());
  }
  r.finish();
  return g;
}

StopTest readStop(const toml::table& t, double modulusStrain) {
  TableReader r(t, "until");
  r.allow({"stress_reached", "axial_strain", "volumetric_strain", "p", "q", "steps",
           "peak_fraction", "peak_min_strain", "time", "projectile_exit", "projectile_stopped"});
  StopTest s;
  if (r.has("stress_reached")) {
    requireTrue(r, "stress_reached");
    s.stressReached = true;
  }
  if (r.has("axial_strain"))
    s.axialStrain = r.quantity("axial_strain", Dimension::none, 0, positive());
  if (r.has("volumetric_strain"))
    s.volumetricStrain = r.quantity("volumetric_strain", Dimension::none, 0, positive());
  if (r.has("p")) s.p = r.quantity("p", Dimension::stress, 0, anyFinite());
  if (r.has("q")) s.q = r.quantity("q", Dimension::stress, 0, anyFinite());
  if (r.has("steps")) s.steps = r.positiveInteger("steps", 1);
  if (r.has("time")) s.time = r.quantity("time", Dimension::time, 0, positive());
  if (r.has("projectile_exit")) {
    requireTrue(r, "projectile_exit");
    s.projectileExit = true;
  }
  if (r.has("projectile_stopped")) {
    requireTrue(r, "projectile_stopped");
    s.projectileStopped = true;
  }
  if (r.has("peak_fraction")) {
    s.peakFraction = r.quantity("peak_fraction", Dimension::none, 0,
                                {[](double v) { return v > 0 && v < 1; }, "a number in (0, 1)"});
    s.peakMinStrain = r.quantity("peak_min_strain", Dimension::none,
                                 peakMinStrainFraction * modulusStrain, nonNegative());
  } else if (r.has("peak_min_strain")) {
    throw ConfigError(fmt::format("{} = {}: allowed: only with peak_fraction",
                                  r.name("peak_min_strain"), describe(*t.get("peak_min_strain"))));
  }
  r.finish();
  if (!s.any())
    throw ConfigError(
        "until = {}: no stop test; allowed: at least one of stress_reached, axial_strain, "
        "volumetric_strain, p, q, steps, peak_fraction, time, projectile_exit, "
        "projectile_stopped");
  return s;
}

const toml::table& goalTable(TableReader& r, const char* key) {
  const toml::table* t = r.subtable(key);
  if (!t)
    throw ConfigError(
        fmt::format("{} is missing; allowed: a goal table such as {{ stress = "
                    "\"50 MPa\", stress_rate = \"100 GPa/s\" }}",
                    key));
  return *t;
}

Stage readStage(const toml::table& t, double modulusStrain, const std::string& defaultName) {
  TableReader r(t, "");
  Stage s;
  s.name = r.text("name", defaultName);
  if (s.name.empty()) throw ConfigError("name = \"\": allowed: a name that is not empty");
  if (r.has("cycle")) s.cycle = int(r.positiveInteger("cycle", 1));
  s.axial = readGoal(goalTable(r, "axial"), "axial", true);
  if (r.has("lateral")) {
    if (r.has("x") || r.has("z"))
      throw ConfigError(
          fmt::format("{}: given beside lateral; allowed: lateral (the four "
                      "lateral plates), or x and z apart",
                      r.has("x") ? "x" : "z"));
    s.lateral[0] = s.lateral[1] = readGoal(goalTable(r, "lateral"), "lateral", false);
    s.lateralShared = true;
  } else {
    if (!r.has("x") && !r.has("z"))
      throw ConfigError(
          "lateral is missing; allowed: lateral (the four lateral plates), or x and z apart");
    s.lateral[0] = readGoal(goalTable(r, "x"), "x", false);
    s.lateral[1] = readGoal(goalTable(r, "z"), "z", false);
    s.lateralShared = false;
  }
  const toml::table* until = r.subtable("until");
  if (!until)
    throw ConfigError(
        "until is missing; allowed: a table of stop tests such as { stress_reached = true }");
  s.stop = readStop(*until, modulusStrain);
  r.finish();

  // what the stop tests need
  const bool anyStress = s.axial.drive == Drive::stress || s.lateral[0].drive == Drive::stress ||
                         s.lateral[1].drive == Drive::stress;
  if (s.stop.stressReached && !anyStress)
    throw ConfigError(
        "until.stress_reached = true: no goal of this stage has a stress target; allowed: "
        "with a stress goal");
  if (s.stop.volumetricStrain < StopTest::never &&
      (s.lateral[0].drive == Drive::removed || s.lateral[1].drive == Drive::removed))
    throw ConfigError(fmt::format(
        "until.volumetric_strain = {}: the lateral plates are removed; allowed: with all six "
        "plates (ev is the plates' box)",
        s.stop.volumetricStrain));
  return s;
}

// the stage table of repetition i (0-based) of n: every array replaced by its i-th value
toml::table repetition(const toml::table& t, std::size_t i, std::size_t n, const std::string& at) {
  toml::table out;
  for (const auto& [key, node] : t) {
    const std::string where =
        at.empty() ? std::string(key.str()) : at + "." + std::string(key.str());
    if (const toml::array* a = node.as_array()) {
      if (a->size() != n)
        throw ConfigError(fmt::format("{} = {}: {} values; allowed: one value per repetition ({})",
                                      where, describe(node), a->size(), n));
      out.insert(key, *a->get(i));
    } else if (const toml::table* sub = node.as_table()) {
      toml::table inner = repetition(*sub, i, n, where);
      inner.is_inline(sub->is_inline());
      out.insert(key, std::move(inner));
    } else {
      out.insert(key, node);
    }
  }
  return out;
}

// reads one entry, prefixing its errors with where it is
template <class F>
auto located(const std::string& where, F&& read) {
  try {
    return read();
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("{}: {}", where, e.what()));
  }
}

}  // namespace

namespace {

// a removed plate pair stays removed: a direction's plates are removed in every stage or
// in none (the strains are measured from the plates that are there at the start)
void checkRemovedThroughout(const std::vector<Stage>& stages,
                            const std::vector<std::string>& where) {
  // d = 0 the axial platens (a free specimen), 1 and 2 the lateral directions
  auto goal = [](const Stage& s, int d) -> const AxisGoal& {
    return d == 0 ? s.axial : s.lateral[d - 1];
  };
  for (int d = 0; d < 3; ++d) {
    const bool first = goal(stages.front(), d).drive == Drive::removed;
    for (std::size_t k = 1; k < stages.size(); ++k)
      if ((goal(stages[k], d).drive == Drive::removed) != first)
        throw ConfigError(fmt::format(
            "{}: {} plates {}; allowed: removed plates (removed = true) in every stage or in "
            "none",
            where[k],
            d == 0 ? "axial" : (stages[k].lateralShared ? "lateral" : (d == 1 ? "x" : "z")),
            first ? "back after the first stage removed them"
                  : "removed, the first stage has them"));
  }
}

}  // namespace

std::vector<Stage> readStages(const toml::array& entries, double modulusStrain) {
  // a path of more stages than this is a mistake, not a test [stages]
  constexpr std::uint64_t maxStages = 100000;
  std::vector<Stage> stages;
  std::vector<std::string> where;  // each stage's place in the file, for messages
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const toml::table* t = entries.get(k)->as_table();
    const std::string entry = fmt::format("protocol stage {}", k + 1);
    if (!t) throw ConfigError(fmt::format("{}: allowed: a [[protocol.stage]] table", entry));
    const auto* nameNode = t->get("name");
    const std::string named = nameNode && nameNode->is_string()
                                  ? fmt::format("{} \"{}\"", entry, nameNode->as_string()->get())
                                  : entry;
    if (!t->contains("repeat")) {
      stages.push_back(located(
          named, [&] { return readStage(*t, modulusStrain, fmt::format("stage {}", k + 1)); }));
      where.push_back(named);
      continue;
    }
    // a repeated group: its stages, in order, `repeat` times
    TableReader r(*t, "");
    const std::int64_t repeat = located(entry, [&] { return r.positiveInteger("repeat", 1); });
    const toml::array* group = located(entry, [&] { return r.array("stages"); });
    located(entry, [&] {
      r.finish();
      return 0;
    });
    if (!group || group->empty())
      throw ConfigError(fmt::format(
          "{}: repeat = {} without stages; allowed: its stages as [[protocol.stage.stages]]", entry,
          repeat));
    // bounded before anything is expanded (found by fuzzing: a billion repetitions)
    if (std::uint64_t(repeat) * group->size() + stages.size() > maxStages)
      throw ConfigError(
          fmt::format("{}: repeat = {} of {} stages: more than {} stages in all; allowed: fewer",
                      entry, repeat, group->size(), maxStages));
    for (std::int64_t i = 0; i < repeat; ++i)
      for (std::size_t j = 0; j < group->size(); ++j) {
        const std::string inner = fmt::format("{} (repeat = {}, repetition {}), its stage {}",
                                              entry, repeat, i + 1, j + 1);
        const toml::table* g = group->get(j)->as_table();
        if (!g) throw ConfigError(fmt::format("{}: allowed: a table", inner));
        if (g->contains("repeat"))
          throw ConfigError(
              fmt::format("{}: repeat inside a repeated group; allowed: one level", inner));
        const auto* n = g->get("name");
        const bool namesEach = n && n->is_array();
        const std::string innerNamed =
            n && n->is_string() ? fmt::format("{} \"{}\"", inner, n->as_string()->get()) : inner;
        Stage s = located(innerNamed, [&] {
          const toml::table one = repetition(*g, std::size_t(i), std::size_t(repeat), "");
          if (one.contains("cycle"))
            throw ConfigError("cycle: set by repeat; allowed: not inside a repeated group");
          return readStage(one, modulusStrain, fmt::format("stage {}.{}", k + 1, j + 1));
        });
        s.cycle = int(i + 1);
        if (!namesEach) s.name += fmt::format(" {}", i + 1);
        stages.push_back(s);
        where.push_back(fmt::format("{} \"{}\"", inner, s.name));
      }
  }
  if (stages.empty())
    throw ConfigError("protocol.stage is missing; allowed: one or more [[protocol.stage]] tables");
  checkRemovedThroughout(stages, where);
  return stages;
}

namespace {

toml::table goalTableOf(const AxisGoal& g) {
  toml::table t;
  switch (g.drive) {
    case Drive::fixed: t.insert("fixed", true); break;
    case Drive::removed: t.insert("removed", true); break;
    case Drive::hold: t.insert("hold", true); break;
    case Drive::strainRate: t.insert("strain_rate", g.strainRate); break;
    case Drive::stress:
      t.insert("stress", g.stress);
      t.insert("stress_rate", g.stressRate);
      break;
    case Drive::ratio: t.insert("ratio", g.ratio); break;
  }
  t.is_inline(true);
  return t;
}

}  // namespace

toml::table stageTable(const Stage& s) {
  toml::table t{{"name", s.name}};
  if (s.cycle > 0) t.insert("cycle", s.cycle);
  t.insert("axial", goalTableOf(s.axial));
  if (s.lateralShared) {
    t.insert("lateral", goalTableOf(s.lateral[0]));
  } else {
    t.insert("x", goalTableOf(s.lateral[0]));
    t.insert("z", goalTableOf(s.lateral[1]));
  }
  toml::table until;
  const StopTest& u = s.stop;
  if (u.stressReached) until.insert("stress_reached", true);
  if (u.axialStrain < StopTest::never) until.insert("axial_strain", u.axialStrain);
  if (u.volumetricStrain < StopTest::never) until.insert("volumetric_strain", u.volumetricStrain);
  if (u.p) until.insert("p", *u.p);
  if (u.q) until.insert("q", *u.q);
  if (u.steps > 0) until.insert("steps", u.steps);
  if (u.time < StopTest::never) until.insert("time", u.time);
  if (u.projectileExit) until.insert("projectile_exit", true);
  if (u.projectileStopped) until.insert("projectile_stopped", true);
  if (u.peakFraction > 0) {
    until.insert("peak_fraction", u.peakFraction);
    until.insert("peak_min_strain", u.peakMinStrain);
  }
  until.is_inline(true);
  t.insert("until", until);
  return t;
}

}  // namespace demcrete
