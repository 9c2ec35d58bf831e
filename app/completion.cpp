#include "app/completion.hpp"

#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <CLI/CLI.hpp>

namespace demcrete {

namespace {

// the words of an option's names (--out, -h), or none for a positional or a hidden option
std::vector<std::string> names(const CLI::Option& o) {
  std::vector<std::string> words;
  if (o.get_group().empty() || !o.nonpositional()) return words;
  for (const std::string& s : o.get_snames()) words.push_back("-" + s);
  for (const std::string& l : o.get_lnames()) words.push_back("--" + l);
  return words;
}

std::string joined(const std::vector<std::string>& words) {
  std::string s;
  for (const std::string& w : words) s += (s.empty() ? "" : " ") + w;
  return s;
}

// how a value is completed: the launcher's two kinds, nothing for a number, else files
std::string valueCompletion(const CLI::Option& o, const std::string& name) {
  if (name == "--launcher") return "compgen -W \"local slurm\" -- \"$cur\"";
  const std::string type = o.get_type_name();
  if (type == "INT" || type == "UINT" || type == "FLOAT") return "";
  return "compgen -f -- \"$cur\"";
}

}  // namespace

std::string bashCompletion(const CLI::App& app) {
  std::vector<const CLI::App*> commands =
      app.get_subcommands([](const CLI::App* c) { return !c->get_group().empty(); });
  std::vector<std::string> commandNames, topOptions;
  for (const CLI::App* c : commands) commandNames.push_back(c->get_name());
  for (const CLI::Option* o : app.get_options())
    for (const std::string& w : names(*o)) topOptions.push_back(w);

  std::string options, values, positionals;
  for (const CLI::App* c : commands) {
    std::vector<std::string> words;
    std::string positional = "config";
    for (const CLI::Option* o : c->get_options()) {
      const std::vector<std::string> n = names(*o);
      for (const std::string& w : n) {
        words.push_back(w);
        if (o->get_expected_max() > 0)
          values += fmt::format("    \"{} {}\") COMPREPLY=($({})); return ;;\n", c->get_name(), w,
                                valueCompletion(*o, w));
      }
      if (!o->nonpositional()) positional = o->get_name();
    }
    options += fmt::format("    {}) opts=\"{}\" ;;\n", c->get_name(), joined(words));
    // a config is a TOML file; any other positional (plot's DIR) a folder
    positionals += fmt::format("    {}) COMPREPLY=($({})) ;;\n", c->get_name(),
                               positional == "config"
                                   ? "compgen -f -X '!*.toml' -- \"$cur\"; compgen -d -- \"$cur\""
                                   : "compgen -d -- \"$cur\"");
  }

  return fmt::format(R"(# bash completion for demcrete, written by `demcrete --bash-completion`
_demcrete() {{
  local cur=${{COMP_WORDS[COMP_CWORD]}} prev=${{COMP_WORDS[COMP_CWORD-1]}} cmd="" opts="" i
  for ((i = 1; i < COMP_CWORD; i++)); do
    case ${{COMP_WORDS[i]}} in
      {}) cmd=${{COMP_WORDS[i]}}; break ;;
    esac
  done
  if [[ -z $cmd ]]; then
    COMPREPLY=($(compgen -W "{} {}" -- "$cur"))
    return
  fi
  case "$cmd $prev" in
{}  esac
  case $cmd in
{}  esac
  if [[ $cur == -* ]]; then
    COMPREPLY=($(compgen -W "$opts" -- "$cur"))
    return
  fi
  case $cmd in
{}  esac
}}
complete -o filenames -F _demcrete demcrete
)",
                     fmt::join(commandNames, "|"), joined(commandNames), joined(topOptions), values,
                     options, positionals);
}

}  // namespace demcrete
