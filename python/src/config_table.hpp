#pragma once
// Configs from Python: a dict with the TOML's keys and values (unit strings included) becomes
// the toml::table the library's readers take, so that a dict and a TOML file go through the
// same checks and give the same messages. And back: TOML tables and JSON as Python objects.
#include <filesystem>
#include <string>

#include <pybind11/pybind11.h>
#include <toml++/toml.h>
#include <nlohmann/json.hpp>

namespace demcrete::python {

namespace py = pybind11;

// a mapping as a table: str keys; values bool, int, float, str, os.PathLike (a string),
// mappings (tables), lists and tuples (arrays; a list of mappings is an array of tables);
// None leaves the key out. Anything else is a ConfigError naming the key (`where` is the
// dotted name of the table, "" at the top).
toml::table tableOf(py::handle mapping, const std::string& where);

// a config given either way: a path (str or os.PathLike) of a TOML file, or a mapping
struct ConfigSource {
  bool isFile = false;
  std::filesystem::path file;  // with isFile
  toml::table root;            // the mapping's table (not read from the file)
  std::filesystem::path dir;   // where relative paths start: the file's folder, or the cwd
  std::string source;          // what names it in the files written
};
ConfigSource configOf(py::handle config, const char* what);

// a path argument (str or os.PathLike)
std::filesystem::path pathOf(py::handle path);

// values as Python objects: tables and objects as dicts, arrays as lists
py::object objectOf(const toml::node& node);
py::object objectOf(const nlohmann::ordered_json& json);

}  // namespace demcrete::python
