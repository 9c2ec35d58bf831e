#include "setup/launcher_config.hpp"

#include <regex>

#include <fmt/format.h>

#include "setup/config_reader.hpp"

namespace demcrete {

bool slurmTimeLimit(const std::string& text) {
  static const std::regex format(R"((\d+-\d+(:\d+){0,2})|(\d+(:\d+){0,2}))");
  return std::regex_match(text, format);
}

LauncherSettings readLauncherTable(const toml::table* config, const toml::table& commandLine) {
  toml::table table = config ? *config : toml::table{};
  for (const auto& [key, value] : commandLine) table.insert_or_assign(key, value);
  TableReader r(table, "launcher");
  LauncherSettings l;
  const std::string type = r.choice("type", "local", {"local", "slurm"});
  l.kind = type == "slurm" ? LauncherKind::slurm : LauncherKind::local;
  if (l.kind == LauncherKind::local) {
    for (const auto& [key, value] : table)
      if (key.str() != "type")
        throw ConfigError(
            fmt::format("launcher.{} = {}: allowed only with launcher.type = \"slurm\"", key.str(),
                        describe(value)));
    return l;
  }
  SlurmSettings& s = l.slurm;
  s.partition = r.text("partition", "");
  s.account = r.text("account", "");
  s.timeLimit = r.text("time_limit", "");
  if (!s.timeLimit.empty() && !slurmTimeLimit(s.timeLimit))
    throw ConfigError(fmt::format(
        "launcher.time_limit = \"{}\": allowed: a Slurm time limit: \"MINUTES\", \"MM:SS\", "
        "\"HH:MM:SS\", \"DAYS-HH\", \"DAYS-HH:MM\" or \"DAYS-HH:MM:SS\"",
        s.timeLimit));
  s.cpusPerRun = int(r.positiveInteger("cpus_per_run", s.cpusPerRun));
  if (const toml::array* extra = r.array("sbatch_args")) {
    for (std::size_t i = 0; i < extra->size(); ++i) {
      const auto* a = extra->get(i)->as_string();
      if (!a || a->get().empty())
        throw ConfigError(fmt::format("launcher.sbatch_args[{}] = {}: allowed: a non-empty string",
                                      i, describe(*extra->get(i))));
      s.sbatchArgs.push_back(a->get());
    }
  }
  s.pollInterval = r.quantity("poll_interval", Dimension::time, s.pollInterval, atLeast(0.1));
  r.finish();
  return l;
}

}  // namespace demcrete
