#include "campaign/campaign.hpp"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "launch/child_runs.hpp"
#include "launch/launcher.hpp"
#include "launch/python_scripts.hpp"
#include "protocol/lab_test.hpp"
#include "protocol/run_checkpoint.hpp"
#include "record/atomic_file.hpp"
#include "record/durable_file.hpp"
#include "record/sample_report.hpp"
#include "setup/config_reader.hpp"
#include "setup/confinement_config.hpp"
#include "setup/launcher_config.hpp"
#include "setup/material_config.hpp"
#include "setup/pack_config.hpp"
#include "setup/packing.hpp"
#include "setup/run_config.hpp"
#include "setup/sample_file.hpp"
#include "setup/sample_measures.hpp"

namespace demcrete {

namespace {

namespace fs = std::filesystem;

struct CampaignTest {
  std::string name;
  fs::path reference;  // empty: none
  fs::path folder;
  std::string role;           // "calibration", "prediction" or "" (the report groups by it)
  int status = -1;            // exit status of its run
  double wall = 0;            // [s]
  std::string job, jobState;  // its Slurm job and that job's last state ("" locally)
  std::size_t index = 0;      // its place among the campaign's [[test]]s
  std::size_t sample = 0;     // which of the campaign's samples it runs on
  bool ownMaterial = false, ownSpecimen = false;
  std::string materialFile;  // its own [material]'s file, absolute ("" if none)
};

// where a sample comes from: packed and saved as `file`, or read from `file`
struct CampaignSample {
  std::string key;  // the same key, the same sample: a [pack] table's text, or the file
  std::optional<PackConfig> pack;
  fs::path file;
  toml::table entry;  // the [sample] table of the runs' configs
};

CampaignSample campaignSampleOf(const toml::table* pack, const toml::table* sampleTable,
                                const fs::path& configDir, const std::string& where) {
  CampaignSample s;
  if (pack) {
    s.pack = readPackTable(pack);
    std::ostringstream text;
    text << *pack;
    s.key = "pack\n" + text.str();
    s.entry = toml::table{{"mean_links", s.pack->mean_links}};
    return s;
  }
  s.entry = *sampleTable;
  const auto* f = sampleTable->get("file");
  if (!f || !f->is_string())
    throw ConfigError(fmt::format(
        "{}sample.file is missing; allowed: the path of a demcrete sample file", where));
  s.file = f->as_string()->get();
  if (s.file.is_relative()) s.file = configDir / s.file;
  s.file = fs::absolute(s.file);
  s.entry.insert_or_assign("file", s.file.string());
  s.key = "file\n" + s.file.string();
  return s;
}

bool validName(const std::string& n) {
  return !n.empty() && std::all_of(n.begin(), n.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

// a reference curve's header: ev,p (hydrostatic) or eps1,...,s1 (triaxial), as
// ../shared/reference/README.md says
void checkReference(const fs::path& file, std::size_t i) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line) && (line.empty() || line[0] == '#')) {
  }
  std::set<std::string> columns;
  std::stringstream header(line);
  for (std::string c; std::getline(header, c, ',');) {
    c.erase(0, c.find_first_not_of(" \t\r"));
    c.erase(c.find_last_not_of(" \t\r") + 1);
    columns.insert(c);
  }
  const bool hydrostatic = columns.contains("ev") && columns.contains("p");
  const bool triaxial = columns.contains("eps1") && columns.contains("s1");
  if (!hydrostatic && !triaxial)
    throw ConfigError(fmt::format(
        "test[{}].reference = \"{}\": header \"{}\"; allowed: a CSV with the columns ev,p or "
        "eps1,eps2,s1,confinement",
        i, file.string(), line));
}

}  // namespace

CampaignOutcome runCampaign(const fs::path& campaignFile, const CampaignOptions& options) {
  return runCampaignTable(parseConfigFile(campaignFile.string()), campaignFile.parent_path(),
                          fs::absolute(campaignFile).string(), options);
}

CampaignOutcome runCampaignTable(const toml::table& root, const fs::path& configDir,
                                 const std::string& source, const CampaignOptions& options) {
  const int jobs = options.jobs;
  if (jobs < 0)
    throw ConfigError(fmt::format("campaign --jobs = {}: allowed: an integer > 0", jobs));
  const fs::path& dir = options.out;
  TableReader top(root, "");
  const toml::table* sampleTable = top.subtable("sample");
  const toml::table* pack = top.subtable("pack");
  const toml::table material = expandMaterialTable(top.subtable("material"), configDir);
  const toml::table* simulation = top.subtable("simulation");
  const toml::table* output = top.subtable("output");
  const toml::table* specimen = top.subtable("specimen");
  // the [[test]] tables of another campaign file first (tests_from), then this file's
  toml::array testTables;
  if (top.has("tests_from")) {
    const fs::path from = configDir / top.text("tests_from", "");
    if (!fs::exists(from))
      throw ConfigError(fmt::format("tests_from = \"{}\": no such file; allowed: a campaign file",
                                    from.string()));
    const toml::table other = parseConfigFile(from.string());
    if (other.contains("tests_from"))
      throw ConfigError(fmt::format(
          "tests_from = \"{}\": that file takes its tests from another one too; allowed: a "
          "campaign file with [[test]] tables of its own",
          from.string()));
    const toml::array* borrowed = other["test"].as_array();
    if (!borrowed || borrowed->empty())
      throw ConfigError(fmt::format(
          "tests_from = \"{}\": no [[test]] tables in it; allowed: a campaign file with some",
          from.string()));
    testTables = *borrowed;
  }
  if (const toml::array* own = top.array("test"))
    for (const toml::node& t : *own) testTables.push_back(t);
  const toml::array* tests = &testTables;
  LauncherSettings launcher = readLauncherTable(top.subtable("launcher"), options.launcher);
  launcher.slurm.jobName = "demcrete-campaign";
  top.finish();
  if (tests->empty())
    throw ConfigError(
        "test is missing; allowed: one or more [[test]] tables, each with name and "
        "[test.protocol], or tests_from");

  // Slurm there and taking these settings before anything is written or submitted
  checkLauncher(launcher);

  // every test's config first, each checked as `run` will read it: nothing runs if one is bad
  std::vector<CampaignTest> list;
  std::vector<toml::table> configs;
  std::set<std::string> names;
  // the samples: the campaign's, and those of the tests with a [test.pack] or [test.sample]
  // of their own (each distinct one once)
  std::vector<CampaignSample> sources;
  auto sourceOf = [&](CampaignSample s) {
    for (std::size_t k = 0; k < sources.size(); ++k)
      if (sources[k].key == s.key) return k;
    sources.push_back(std::move(s));
    return sources.size() - 1;
  };
  std::optional<std::size_t> campaignSample;
  if (pack || sampleTable)
    campaignSample = sourceOf(campaignSampleOf(pack, sampleTable, configDir, ""));
  for (std::size_t i = 0; i < tests->size(); ++i) {
    const toml::table* t = tests->get(i)->as_table();
    if (!t) throw ConfigError(fmt::format("test[{}]: allowed: a table", i));
    TableReader r(*t, fmt::format("test[{}]", i));
    CampaignTest test;
    test.index = i;
    test.name = r.text("name", "");
    if (!r.has("name") || !validName(test.name) || names.contains(test.name))
      throw ConfigError(
          fmt::format("test[{}].name = \"{}\": allowed: a unique name of letters, digits, _ and -",
                      i, test.name));
    names.insert(test.name);
    const bool chosen = options.only.empty() || std::find(options.only.begin(), options.only.end(),
                                                          test.name) != options.only.end();
    if (r.has("reference")) {
      test.reference = configDir / r.text("reference", "");
      if (!fs::exists(test.reference))
        throw ConfigError(
            fmt::format("test[{}].reference = \"{}\": no such file", i, test.reference.string()));
      test.reference = fs::absolute(test.reference);
      checkReference(test.reference, i);
    }
    test.role = r.choice("role", "", {"", "calibration", "prediction"});
    const toml::table* protocol = r.subtable("protocol");
    toml::table borrowed;  // the [protocol] of another config (protocol_from)
    if (r.has("protocol_from")) {
      const fs::path from = configDir / r.text("protocol_from", "");
      if (protocol)
        throw ConfigError(fmt::format(
            "test[{}].protocol_from = \"{}\": given beside [test.protocol]; allowed: one of "
            "the two",
            i, from.string()));
      if (!fs::exists(from))
        throw ConfigError(
            fmt::format("test[{}].protocol_from = \"{}\": no such file", i, from.string()));
      const toml::table other = parseConfigFile(from.string());
      const toml::table* p = other["protocol"].as_table();
      if (!p)
        throw ConfigError(fmt::format(
            "test[{}].protocol_from = \"{}\": it has no [protocol] table; allowed: a run "
            "config",
            i, from.string()));
      borrowed = *p;
      protocol = &borrowed;
    }
    if (!protocol)
      throw ConfigError(
          fmt::format("test[{}].protocol is missing; allowed: a [test.protocol] table as the "
                      "[protocol] of demcrete run, or protocol_from = \"a run config\"",
                      i));
    // a test's own sample, material or specimen replaces the campaign's
    const toml::table* ownPack = r.subtable("pack");
    const toml::table* ownSample = r.subtable("sample");
    const toml::table* ownMaterial = r.subtable("material");
    const toml::table* ownSpecimen = r.subtable("specimen");
    r.finish();
    // its sample, material and specimen, checked for every test (a sample's file name, K in
    // sample_K.sample, follows the order of the whole list, whatever `only` chooses)
    const std::string where = fmt::format("test[{}].", i);
    const std::string named = fmt::format("test[{}] \"{}\": ", i, test.name);
    if (ownPack && ownSample)
      throw ConfigError(
          fmt::format("{}pack and {}sample given together; allowed: one of the two", where, where));
    toml::table ownMaterialTable;
    try {
      if (ownPack || ownSample)
        test.sample = sourceOf(campaignSampleOf(ownPack, ownSample, configDir, where));
      if (ownMaterial) ownMaterialTable = expandMaterialTable(ownMaterial, configDir);
      if (ownMaterial && ownMaterial->contains("file"))
        test.materialFile =
            fs::absolute(configDir / ownMaterial->get("file")->value_or(std::string()))
                .lexically_normal()
                .string();
    } catch (const ConfigError& e) {
      throw ConfigError(named + e.what());
    }
    if (!ownPack && !ownSample) {
      if (!campaignSample)
        throw ConfigError(fmt::format(
            "{}sample is missing; allowed: a [sample] table with file or a [pack] table, for "
            "the campaign or for the test",
            where));
      test.sample = *campaignSample;
    }
    test.ownMaterial = ownMaterial != nullptr;
    test.ownSpecimen = ownSpecimen != nullptr;
    if (!chosen) continue;  // left out by `only`: read and checked so far, not run
    test.folder = dir / test.name;
    toml::table config;
    config.insert("material", ownMaterial ? ownMaterialTable : material);
    config.insert("protocol", *protocol);
    if (simulation) config.insert("simulation", *simulation);
    if (output) config.insert("output", *output);
    if (ownSpecimen || specimen) config.insert("specimen", ownSpecimen ? *ownSpecimen : *specimen);
    configs.push_back(config);
    list.push_back(test);
  }
  for (const std::string& n : options.only)
    if (!names.contains(n))
      throw ConfigError(
          fmt::format("campaign --only: no test \"{}\"; allowed: the names of its "
                      "[[test]] tables",
                      n));

  // where each sample will be: packed and saved (the campaign's as sample.sample, a test's
  // own as sample_K.sample), or the file given
  for (std::size_t k = 0; k < sources.size(); ++k) {
    CampaignSample& src = sources[k];
    if (!src.pack) continue;
    src.file = fs::absolute(dir / (campaignSample == k ? std::string("sample.sample")
                                                       : fmt::format("sample_{}.sample", k)));
    src.entry.insert_or_assign("file", src.file.string());
  }
  // every test's config, checked as `run` will read it, before anything is made or run
  std::vector<RunConfig> runConfigs;
  for (std::size_t i = 0; i < list.size(); ++i) {
    configs[i].insert("sample", sources[list[i].sample].entry);
    std::ostringstream text;
    text << "# written by demcrete campaign " << source << "\n" << configs[i] << "\n";
    writeFileAtomically(list[i].folder / "config.toml", text.str());
    try {
      runConfigs.push_back(readRunConfig(list[i].folder / "config.toml"));
      const CampaignSample& src = sources[list[i].sample];
      if (src.pack) checkConfinementShape(runConfigs.back().confinement, src.pack->settings.shape);
    } catch (const ConfigError& e) {
      throw ConfigError(fmt::format("test[{}] \"{}\": {}", list[i].index, list[i].name, e.what()));
    }
  }
  // each sample, once, and the report of the campaign's (or the first test's) for the
  // campaign's report (figs. 9-10)
  std::vector<Sample> samples(sources.size());
  for (std::size_t k = 0; k < sources.size(); ++k) {
    const CampaignSample& src = sources[k];
    if (std::none_of(list.begin(), list.end(),
                     [k](const CampaignTest& t) { return t.sample == k; }))
      continue;  // no test chosen runs on it
    samples[k] = src.pack ? generatePacking(src.pack->settings) : readSample(src.file);
    if (src.pack) writeSample(src.file, samples[k]);
  }
  if (list.empty()) throw ConfigError("campaign --only: no test chosen");
  const std::size_t shown = campaignSample && !samples[*campaignSample].radius.empty()
                                ? *campaignSample
                                : list.front().sample;
  const double meanLinks = sources[shown].entry["mean_links"].value_or(defaultMeanLinks);
  writeFileAtomically(dir / "sample.json",
                      toJson(measureSample(samples[shown], meanLinks)).dump(2) + "\n");

  // the runs: independent processes or Slurm jobs, a thread each unless there are fewer tests
  // than cores (through Slurm: each run's own CPUs)
  const LaunchPlan plan = planRuns(launcher, list.size(), jobs, usableCores());
  const int threads = plan.threads;
  const std::string self = demcreteProgram();
  auto runArgs = [&](const CampaignTest& t, int n) {
    return std::vector<std::string>{self,
                                    "run",
                                    (t.folder / "config.toml").string(),
                                    "--out",
                                    t.folder.string(),
                                    "--threads",
                                    std::to_string(n)};
  };
  std::vector<ChildRun> runs;
  for (const CampaignTest& t : list) {
    ChildRun run;
    run.args = runArgs(t, threads);
    run.threads = threads;
    run.stdoutFile = t.folder / "run.json";
    run.stderrFile = t.folder / "run.log";
    runs.push_back(run);
  }
  // a run killed before goes on from its checkpoint, where that belongs to the same config,
  // sample and build (docs/RELIABILITY.md); another one starts again
  const std::uint64_t build = programHash(self);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::filesystem::path folder = list[i].folder;
    if (!fs::exists(checkpointFile(folder)) && !fs::exists(previousOf(checkpointFile(folder))))
      continue;
    const CheckpointInfo info =
        inspectCheckpoint(folder, labTestIdentity(runConfigs[i], samples[list[i].sample], build));
    if (info.usable) {
      runs[i].args.push_back("--resume");
      options.log(fmt::format("campaign: {} resumes from its checkpoint at step {}", list[i].name,
                              info.step));
    } else {
      options.log(fmt::format("campaign: {} starts again: its checkpoint is of no use ({})",
                              list[i].name, info.problem));
    }
  }
  ChildEvents events;
  events.log = [&](const std::string& line) { options.log("campaign: " + line); };
  events.started = [&](std::size_t i) {
    const std::string job = runs[i].job.empty() ? "" : fmt::format("job {}, ", runs[i].job);
    options.log(fmt::format("campaign: {} started ({}{} threads)", list[i].name, job, threads));
  };
  events.finished = [&](std::size_t i) {
    CampaignTest& t = list[i];
    t.status = runs[i].status;
    t.wall = runs[i].wall;
    t.job = runs[i].job;
    t.jobState = runs[i].jobState;
    if (t.status == 127 && t.wall == 0 && t.job.empty())
      options.log(fmt::format("campaign: {} not started", t.name));
    else if (t.status == 0)
      options.log(fmt::format("campaign: {} done in {:.1f} s{}", t.name, t.wall,
                              t.job.empty() ? "" : fmt::format(" (job {} {})", t.job, t.jobState)));
    else
      options.log(fmt::format("campaign: {} FAILED in {:.1f} s ({})", t.name, t.wall,
                              failureText(runs[i])));
  };
  // threads follow the free cores: once no test waits, the cores of those that ended go to
  // those still running, each stopped at a checkpoint and resumed on more threads (the same
  // bits on any thread count)
  GrowOnFreeCores grow;
  grow.cores = std::min(plan.parallel * threads, usableCores());  // not more jobs than cores
  grow.stoppedStatus = exitInterrupted;
  const auto campaignStart = fs::file_time_type::clock::now();
  grow.restartArgs = [&](std::size_t i, int more) {
    const fs::path folder = list[i].folder;
    // killed by the signal after it had finished (its summary written since the campaign
    // started, its checkpoints removed): done, nothing to start again
    std::error_code e;
    if (runs[i].status == 128 + SIGTERM && fs::exists(folder / "summary.json", e) &&
        fs::last_write_time(folder / "summary.json", e) >= campaignStart &&
        !fs::exists(checkpointFile(folder), e))
      return std::vector<std::string>{};
    std::vector<std::string> args = runArgs(list[i], more);
    // from its checkpoint where it wrote one of use (one stopped before it could write one
    // starts again: the same bits)
    if ((fs::exists(checkpointFile(folder), e) ||
         fs::exists(previousOf(checkpointFile(folder)), e)) &&
        inspectCheckpoint(folder, labTestIdentity(runConfigs[i], samples[list[i].sample], build))
            .usable)
      args.push_back("--resume");
    return args;
  };
  grow.grows = [&](std::size_t i, int more) {
    options.log(fmt::format(
        "campaign: {} {} on {} threads (cores freed)", list[i].name,
        runs[i].args.back() == "--resume" ? "goes on from its checkpoint" : "starts again", more));
  };
  launchChildren(launcher, runs, plan, dir / "slurm", events, grow);

  // what the report reads
  nlohmann::ordered_json j;
  j["campaign"] = source;
  j["sample"] = sources[shown].file.string();
  if (const toml::table* m = root["material"].as_table(); m && m->contains("file"))
    j["material_file"] = fs::absolute(configDir / m->get("file")->value_or(std::string()))
                             .lexically_normal()
                             .string();
  j["launcher"] = launcherName(launcher.kind);
  j["jobs"] = plan.parallel > 0 ? std::min<int>(plan.parallel, int(list.size())) : int(list.size());
  j["threads_per_run"] = threads;
  nlohmann::ordered_json entries = nlohmann::ordered_json::array();
  std::size_t failed = 0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const CampaignTest& t = list[i];
    entries.push_back({{"name", t.name},
                       {"folder", t.name},
                       {"reference", t.reference.string()},
                       {"role", t.role},
                       {"status", t.status},
                       {"wall_s", t.wall}});
    // a specimen of its own: the report says so beside its name
    if (sources[t.sample].file != sources[shown].file)
      entries.back()["sample"] = sources[t.sample].file.string();
    if (t.ownMaterial) entries.back()["material_file"] = t.materialFile;
    if (t.ownSpecimen) entries.back()["own_specimen"] = true;
    if (runs[i].segments > 1) entries.back()["threads_at_end"] = runs[i].threads;
    if (!t.job.empty()) {
      entries.back()["job"] = t.job;
      entries.back()["job_state"] = t.jobState;
    }
    failed += t.status != 0;
  }
  j["tests"] = entries;
  writeFileAtomically(dir / "campaign.json", j.dump(2) + "\n");
  makeReport(dir.string());
  return {fs::absolute(dir) / "report.html", list.size(), failed};
}

}  // namespace demcrete
