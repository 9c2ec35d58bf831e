#include "setup/launcher_config.hpp"

#include <regex>

#include <fmt/format.h>

#include "setup/config_reader.hpp"

namespace demcrete {

bool slurmTimeLimit(const std::string& text) {
  static const std::regex format(R"((\d+-\d+(:\d+){0,2})|(\d+(:\d+){0,2}))");
  return std::regex_match(text, format);
}

namespace {

// the Slurm keys of a [launcher] table whose type is "slurm"; any other key is an error
SlurmSettings readSlurmKeys(const toml::table& table) {
  TableReader r(table, "launcher");
  r.text("type", "");
  SlurmSettings s;
  s.partition = r.text("partition", "");
  s.account = r.text("account", "");
  s.timeLimit = r.text("time_limit", "");
  if (!s.timeLimit.empty() && !slurmTimeLimit(s.timeLimit))
    throw ConfigError(fmt::format(
        "launcher.time_limit = \"{}\": allowed: a Slurm time limit: \"MINUTES\", \"MM:SS\", "
        "\"HH:MM:SS\", \"DAYS-HH\", \"DAYS-HH:MM\" or \"DAYS-HH:MM:SS\"",
        s.timeLimit));
  s.cpusPerRun = int(r.positiveInteger("cpus_per_run", s.cpusPerRun));
  s.ranksPerRun = int(r.positiveInteger("ranks", s.ranksPerRun));
  if (const toml::array* extra = r.array("sbatch_args")) {
    for (std::size_t i = 0; i < extra->size(); ++i) {
      const auto* a = extra->get(i)->as_string();
      if (!a || a->get().empty())
        throw ConfigError(fmt::format("launcher.sbatch_args[{}] = {}: allowed: a non-empty string",
                                      i, describe(*extra->get(i))));
      // (srun asks each run's tasks of the job: a shape of their own would not fit it)
      const std::string& arg = a->get();
      const std::string name = arg.substr(0, arg.find('='));
      const bool shortShape = arg.size() >= 2 && (arg.starts_with("-n") || arg.starts_with("-c")) &&
                              arg.find_first_not_of("0123456789", 2) == std::string::npos;
      if (s.ranksPerRun > 1 && (shortShape || name == "--ntasks" || name == "--ntasks-per-node" ||
                                name == "--cpus-per-task"))
        throw ConfigError(fmt::format(
            "launcher.sbatch_args[{}] = \"{}\": allowed with ranks = {}: no --ntasks or "
            "--cpus-per-task (ranks and cpus_per_run set them)",
            i, arg, s.ranksPerRun));
      s.sbatchArgs.push_back(arg);
    }
  }
  s.pollInterval = r.quantity("poll_interval", Dimension::time, s.pollInterval, atLeast(0.1));
  r.finish();
  return s;
}

LauncherKind typeOf(const toml::table& table) {
  TableReader r(table, "launcher");
  return r.choice("type", "local", {"local", "slurm"}) == "slurm" ? LauncherKind::slurm
                                                                  : LauncherKind::local;
}

// a table of type local holds nothing else
void checkLocal(const toml::table& table) {
  for (const auto& [key, value] : table)
    if (key.str() != "type")
      throw ConfigError(fmt::format("launcher.{} = {}: allowed only with launcher.type = \"slurm\"",
                                    key.str(), describe(value)));
}

}  // namespace

LauncherSettings readLauncherTable(const toml::table* config, const toml::table& commandLine) {
  const toml::table own = config ? *config : toml::table{};
  toml::table table = own;
  for (const auto& [key, value] : commandLine) table.insert_or_assign(key, value);
  LauncherSettings l;
  l.kind = typeOf(table);
  if (l.kind == LauncherKind::slurm) {
    l.slurm = readSlurmKeys(table);
    return l;
  }
  // locally: the command line gives no Slurm key; a config of type slurm that the command
  // line runs locally is still checked, so that its errors do not wait for its next use
  checkLocal(commandLine);
  if (typeOf(own) == LauncherKind::slurm)
    readSlurmKeys(own);
  else
    checkLocal(own);
  return l;
}

}  // namespace demcrete
