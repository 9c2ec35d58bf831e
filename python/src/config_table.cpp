#include "config_table.hpp"

#include <fmt/format.h>

#include "setup/config_reader.hpp"

namespace demcrete::python {

namespace {

std::string dotted(const std::string& where, const std::string& key) {
  return where.empty() ? key : where + "." + key;
}

bool isPath(py::handle value) {
  // kept for the interpreter's life (a static py::object would be released after it ends)
  static const py::handle pathLike =
      py::object(py::module_::import("os").attr("PathLike")).release();
  return py::isinstance<py::str>(value) || py::isinstance(value, pathLike);
}

std::string reprOf(py::handle value) { return py::repr(value).cast<std::string>(); }

toml::array arrayOf(py::handle sequence, const std::string& name);

// one value, handed to `put` as the TOML value it becomes; `name` is its dotted name for
// messages
template <class Put>
void convert(py::handle value, const std::string& name, Put&& put) {
  // numpy arrays and scalars as the Python lists and numbers they hold
  if (!py::isinstance<py::str>(value) && py::hasattr(value, "tolist"))
    return convert(value.attr("tolist")(), name, put);
  // bool before int: Python's bool is an int
  if (py::isinstance<py::bool_>(value)) return put(value.cast<bool>());
  if (py::isinstance<py::int_>(value)) {
    const long long v = PyLong_AsLongLong(value.ptr());
    if (v == -1 && PyErr_Occurred()) {
      PyErr_Clear();
      throw ConfigError(
          fmt::format("{} = {}: out of range; allowed: a 64-bit integer", name, reprOf(value)));
    }
    return put(std::int64_t(v));
  }
  if (py::isinstance<py::float_>(value)) return put(value.cast<double>());
  if (isPath(value)) return put(pathOf(value).string());
  if (py::isinstance<py::dict>(value) || py::hasattr(value, "keys"))
    return put(tableOf(value, name));
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value))
    return put(arrayOf(value, name));
  throw ConfigError(fmt::format(
      "{} = {}: wrong type; allowed: a number, a string (with a unit), a bool, a list or a dict",
      name, reprOf(value)));
}

toml::array arrayOf(py::handle sequence, const std::string& name) {
  toml::array array;
  std::size_t i = 0;
  for (py::handle item : sequence) {
    const std::string itemName = fmt::format("{}[{}]", name, i++);
    if (item.is_none()) throw ConfigError(fmt::format("{} = None: allowed: a value", itemName));
    convert(item, itemName, [&](auto&& v) { array.push_back(std::move(v)); });
  }
  return array;
}

}  // namespace

std::filesystem::path pathOf(py::handle path) {
  static const py::handle fspath = py::object(py::module_::import("os").attr("fspath")).release();
  return std::filesystem::path(fspath(path).cast<std::string>());
}

toml::table tableOf(py::handle mapping, const std::string& where) {
  toml::table table;
  const py::object items = mapping.attr("items")();
  for (py::handle item : items) {
    const py::tuple pair = py::reinterpret_borrow<py::tuple>(item);
    if (!py::isinstance<py::str>(pair[0]))
      throw ConfigError(fmt::format("{}: key {} is not a string; allowed: string keys",
                                    where.empty() ? "config" : where, reprOf(pair[0])));
    const std::string key = pair[0].cast<std::string>();
    if (pair[1].is_none()) continue;
    convert(pair[1], dotted(where, key),
            [&](auto&& v) { table.insert_or_assign(key, std::move(v)); });
  }
  return table;
}

ConfigSource configOf(py::handle config, const char* what) {
  ConfigSource c;
  if (isPath(config)) {
    c.isFile = true;
    c.file = pathOf(config);
    c.dir = c.file.parent_path();
    c.source = std::filesystem::absolute(c.file).string();
    return c;
  }
  if (!py::isinstance<py::dict>(config) && !py::hasattr(config, "keys"))
    throw ConfigError(
        fmt::format("{} = {}: allowed: the path of a TOML file, or a dict", what, reprOf(config)));
  c.root = tableOf(config, "");
  c.dir = std::filesystem::current_path();
  c.source = fmt::format("a Python dict (paths from {})", c.dir.string());
  return c;
}

py::object objectOf(const toml::node& node) {
  if (const auto* t = node.as_table()) {
    py::dict d;
    for (const auto& [key, value] : *t) d[py::str(std::string(key.str()))] = objectOf(value);
    return d;
  }
  if (const auto* a = node.as_array()) {
    py::list l;
    for (const toml::node& item : *a) l.append(objectOf(item));
    return l;
  }
  if (const auto* s = node.as_string()) return py::str(s->get());
  if (const auto* i = node.as_integer()) return py::int_(i->get());
  if (const auto* f = node.as_floating_point()) return py::float_(f->get());
  if (const auto* b = node.as_boolean()) return py::bool_(b->get());
  std::ostringstream text;
  node.visit([&](const auto& v) { text << v; });
  return py::str(text.str());  // dates and times, which no demcrete config uses
}

py::object objectOf(const nlohmann::ordered_json& j) {
  switch (j.type()) {
    case nlohmann::ordered_json::value_t::object: {
      py::dict d;
      for (const auto& [key, value] : j.items()) d[py::str(key)] = objectOf(value);
      return d;
    }
    case nlohmann::ordered_json::value_t::array: {
      py::list l;
      for (const auto& item : j) l.append(objectOf(item));
      return l;
    }
    case nlohmann::ordered_json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::ordered_json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::ordered_json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case nlohmann::ordered_json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case nlohmann::ordered_json::value_t::number_float: return py::float_(j.get<double>());
    default: return py::none();
  }
}

}  // namespace demcrete::python
