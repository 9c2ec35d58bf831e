// demcrete.Material, demcrete.Sample and demcrete.pack: the [material] table as an object,
// sample files and texts, and the sample generator of `demcrete pack`.
#include <filesystem>
#include <utility>

#include <fmt/format.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "config_table.hpp"
#include "record/sample_report.hpp"
#include "setup/config_reader.hpp"
#include "setup/material_config.hpp"
#include "setup/pack_config.hpp"
#include "setup/sample_file.hpp"
#include "setup/sample_making.hpp"
#include "setup/sample_measures.hpp"

namespace demcrete::python {

namespace {

// a table from a positional mapping (or None) and keyword arguments, the keywords winning
toml::table mergedTable(py::handle mapping, const py::kwargs& keys, const std::string& where) {
  toml::table table;
  if (!mapping.is_none()) {
    if (!py::isinstance<py::dict>(mapping) && !py::hasattr(mapping, "keys"))
      throw ConfigError(fmt::format("{}: {}: allowed: a dict of its keys", where,
                                    py::repr(mapping).cast<std::string>()));
    table = tableOf(mapping, where);
  }
  for (auto&& [key, value] : tableOf(keys, where)) table.insert_or_assign(key, value);
  return table;
}

PyMaterial readMaterialTable(const toml::table& given) {
  PyMaterial m;
  m.table = expandMaterialTable(&given, std::filesystem::current_path());
  m.material = readMaterial(&m.table);
  return m;
}

// the numeric [material] keys, as attributes
struct MaterialField {
  const char* name;
  double Material::*member;
};
constexpr MaterialField materialFields[] = {
    {"young", &Material::young},
    {"alpha", &Material::alpha},
    {"beta", &Material::beta},
    {"eps_max", &Material::eps_max},
    {"tensile_strength", &Material::tensile_strength},
    {"cohesion", &Material::cohesion},
    {"softening", &Material::softening},
    {"friction_angle_link", &Material::friction_angle_link},
    {"friction_angle_contact", &Material::friction_angle_contact},
    {"zeta1", &Material::zeta1},
    {"zeta2", &Material::zeta2},
    {"zeta3", &Material::zeta3},
    {"lambda", &Material::lambda},
    {"interaction_range", &Material::interaction_range},
    {"rolling_plasticity", &Material::rolling_plasticity},
    {"rolling_stiffness", &Material::rolling_stiffness},
    {"density", &Material::density},
    {"damping", &Material::damping},
    {"platen_friction", &Material::platen_friction},
};

std::shared_ptr<PySample> madeSample(MadeSample made) {
  auto s = std::make_shared<PySample>();
  s->sample = std::move(made.sample);
  s->report = toJson(made.report);
  return s;
}

std::shared_ptr<PySample> plainSample(Sample sample) {
  auto s = std::make_shared<PySample>();
  s->sample = std::move(sample);
  return s;
}

py::tuple tupleOf(const Vec3& v) { return py::make_tuple(v.x, v.y, v.z); }

}  // namespace

PyMaterial materialOf(py::handle material) {
  if (material.is_none()) return {};
  if (py::isinstance<PyMaterial>(material)) return material.cast<PyMaterial>();
  return readMaterialTable(mergedTable(material, py::kwargs(), "material"));
}

void addSamples(py::module_& m) {
  py::class_<PyMaterial> material(m, "Material",
                                  R"(The local parameters ([material], SPEC section 10).

Material(config=None, /, **keys): the keys of a [material] table, as numbers in SI units
or strings with a unit ("25 GPa", "30 deg"), from a dict and/or keywords (keywords win);
absent keys take the paper's Table 1 values. file="calibrated.toml" reads the [material]
of that file first (relative to the current folder), the other keys overriding it. A bad
key or value raises ConfigError with the command line's message.)");
  material.def(py::init([](py::object config, const py::kwargs& keys) {
                 return readMaterialTable(mergedTable(config, keys, "material"));
               }),
               py::arg("config") = py::none(), py::pos_only());
  for (const MaterialField& f : materialFields) {
    const auto member = f.member;
    material.def_property_readonly(f.name,
                                   [member](const PyMaterial& p) { return p.material.*member; });
  }
  material
      .def_property_readonly(
          "link_shear_failure",
          [](const PyMaterial& p) { return std::string(name(p.material.link_shear_failure)); })
      .def_property_readonly(
          "compaction_unloading",
          [](const PyMaterial& p) { return std::string(name(p.material.compaction_unloading)); })
      .def_property_readonly(
          "tensile_rate_law",
          [](const PyMaterial& p) { return std::string(name(p.material.tensile_rate_law)); })
      .def_property_readonly("tensile_rate_reference",
                             [](const PyMaterial& p) { return p.material.tensile_rate_reference; })
      .def_property_readonly(
          "interaction_range_given", &PyMaterial::interactionRangeGiven,
          "whether the config gave gamma (else a Simulation solves it for its mean link count)")
      .def(
          "as_dict", [](const PyMaterial& p) { return objectOf(materialTable(p.material)); },
          "every key as resolved, in SI units")
      .def("__repr__", [](const PyMaterial& p) {
        std::string text = "demcrete.Material(";
        for (const auto& [key, value] : materialTable(p.material))
          text += fmt::format("{}{}={}", text.back() == '(' ? "" : ", ", key.str(),
                              py::repr(objectOf(value)).cast<std::string>());
        return text + ")";
      });

  py::class_<PySample, std::shared_ptr<PySample>>(m, "Sample", R"(A packing of spheres in a box.

Sample.load(path) reads a demcrete sample file, Sample.from_text(path, box=None) an
`x y z r` text (YADE's SpherePack text too); pack() generates one. positions and radii are
read-only views (no copy) that keep the sample alive.)")
      .def_static(
          "load", [](py::handle path) { return plainSample(readSample(pathOf(path))); },
          py::arg("path"), "read a demcrete sample file (every bit as saved)")
      .def(
          "save", [](const PySample& s, py::handle path) { writeSample(pathOf(path), s.sample); },
          py::arg("path"), "write a demcrete sample file (%.17g: it reads back bit for bit)")
      .def_static(
          "from_text",
          [](py::handle path, py::object box) {
            std::optional<Box> b;
            if (!box.is_none()) {
              const toml::table t = tableOf(py::dict(py::arg("box") = box), "from_text");
              TableReader r(t, "from_text");
              b = Box{{0, 0, 0}, r.vector("box", Dimension::length, {})};
            }
            return plainSample(importSphereText(pathOf(path), b));
          },
          py::arg("path"), py::arg("box") = py::none(),
          "read `x y z r` lines; the box spans [0, box] when given (side lengths), else the "
          "spheres' bounding box")
      .def(
          "to_text",
          [](const PySample& s, py::handle path) { exportSphereText(pathOf(path), s.sample); },
          py::arg("path"), "write `x y z r` lines (%.17g)")
      .def_property_readonly(
          "positions",
          [](py::object self) { return viewOf(self.cast<PySample&>().sample.position, self); },
          "(n, 3) sphere centres [m], a read-only view")
      .def_property_readonly(
          "radii",
          [](py::object self) { return viewOf(self.cast<PySample&>().sample.radius, self); },
          "(n,) radii [m], a read-only view")
      .def_property_readonly(
          "box",
          [](const PySample& s) {
            return py::make_tuple(tupleOf(s.sample.box.lo), tupleOf(s.sample.box.hi));
          },
          "((x, y, z) low corner, (x, y, z) high corner) [m]")
      .def_property_readonly(
          "seed", [](const PySample& s) { return s.sample.seed; },
          "the seed that generated it (0: imported)")
      .def_property_readonly(
          "report",
          [](const PySample& s) { return s.report ? objectOf(*s.report) : py::object(py::none()); },
          "the report of `demcrete pack` (a dict) for a sample made by pack(), else None")
      .def(
          "measure",
          [](const PySample& s, double meanLinks) {
            return objectOf(toJson(measureSample(s.sample, meanLinks)));
          },
          py::arg("mean_links") = defaultMeanLinks,
          "the sample report (compacity, radii, gamma for mean_links, fabric, histograms)")
      .def("__len__", [](const PySample& s) { return s.sample.size(); })
      .def("__repr__", [](const PySample& s) {
        const Vec3 size = s.sample.box.size();
        return fmt::format("demcrete.Sample({} spheres, box {:g} x {:g} x {:g} m, seed {})",
                           s.sample.size(), size.x, size.y, size.z, s.sample.seed);
      });

  m.def(
      "pack",
      [](py::object config, py::object importText, const py::kwargs& keys) {
        PackConfig c;
        if (py::isinstance<py::str>(config) || py::hasattr(config, "__fspath__")) {
          if (!keys.empty())
            throw ConfigError("pack: keywords beside a config file; allowed: one of the two");
          c = readPackConfig(pathOf(config).string());
        } else {
          const toml::table table = mergedTable(config, keys, "pack");
          c = readPackTable(&table);
        }
        const std::string text = importText.is_none() ? "" : pathOf(importText).string();
        py::gil_scoped_release release;
        return madeSample(makeSample(c, text));
      },
      py::arg("config") = py::none(), py::pos_only(), py::kw_only(),
      py::arg("import_text") = py::none(),
      R"(A sample as `demcrete pack` makes it: pack(config=None, /, *, import_text=None, **keys).

config: a dict of [pack] keys or the path of a TOML file with a [pack] table; keywords
are [pack] keys too (n_particles, box, compacity, seed, ...); nothing: the paper's
10,000-sphere sample. import_text: read `x y z r` text instead of generating (then only
box and mean_links may be given). The result carries its report (Sample.report).)");
}

}  // namespace demcrete::python
