// crater.Scene: a scene file read and checked by the scene reader, values changed by set()
// with the checks and messages of `--set KEY=VALUE`, and check() giving the figures
// `crater check` prints (run/scene_check.hpp) as a dict.
#include <pybind11/stl.h>

#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "python/bindings.hpp"
#include "run/bed_structure_report.hpp"
#include "run/scene_check.hpp"
#include "scene/scene_reader.hpp"

namespace crater::python {

SceneDef PyScene::read(const std::vector<std::string>& overrides) const {
  if (path.empty()) return parseScene(text, "<text>", overrides);
  return readScene(path, overrides);
}

namespace {

// A Python value as the YAML text `--set KEY=VALUE` takes: a string as it is (YAML reads
// it, as it reads the command line's), anything else as JSON, which is YAML.
std::string yamlText(const py::handle& value) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  py::object json = py::module_::import("json");
  py::object tolist = py::cpp_function([](py::object o) -> py::object {
    if (py::hasattr(o, "tolist")) return o.attr("tolist")();  // numpy arrays and scalars
    throw py::type_error("cannot give a " + std::string(py::str(o.get_type())) + " as a scene value");
  });
  return json.attr("dumps")(value, py::arg("default") = tolist, py::arg("allow_nan") = true).cast<std::string>();
}

py::object jsonToPython(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

/// The pairs of used materials as `crater check` tables them: one dict a pair, an
/// `*_from_entry` flag saying whether a `contacts:` entry or the mixing rule gave the value.
py::list materialPairsList(const std::vector<CheckedMaterialPair>& pairs) {
  py::list out;
  for (const CheckedMaterialPair& m : pairs) {
    py::dict pair;
    pair["pair"] = py::make_tuple(m.a, m.b);
    pair["restitution"] = m.restitution;
    pair["restitution_from_entry"] = m.restitution_from_entry;
    pair["friction"] = m.friction;
    pair["friction_from_entry"] = m.friction_from_entry;
    pair["damping"] = m.damping;
    pair["effective_modulus"] = m.effective_modulus;
    out.append(pair);
  }
  return out;
}

py::dict checkDict(const PyScene& scene, bool prepare_bed) {
  const SceneCheck c = checkSceneFigures(scene.def);
  const StepChoice& step = c.step;
  if (step.dt > step.limit) {
    throw InputError("time.dt = " + std::to_string(step.dt) + " s is above the stability limit " +
                     std::to_string(step.limit) + " s");
  }
  py::dict d;
  d["name"] = c.name;
  d["source_path"] = c.source_path;
  d["bodies"] = c.bodies;
  if (c.given_bed) {
    py::dict bed;
    bed["file"] = c.given_bed->file;
    bed["grains"] = c.given_bed->grains;
    bed["r_min"] = c.given_bed->r_min;
    bed["r_max"] = c.given_bed->r_max;
    d["given_bed"] = bed;
  } else {
    d["given_bed"] = py::none();
  }
  py::list groups;
  for (const CheckedBodyGroup& g : c.groups) {
    py::dict group;
    group["label"] = g.label;
    group["count"] = g.count;
    group["radius"] = g.radius;
    group["mass"] = g.mass;
    group["inertia"] = g.inertia;
    group["material"] = g.material.empty() ? py::object(py::none()) : py::object(py::str(g.material));
    groups.append(group);
  }
  d["groups"] = groups;
  d["material_pairs"] = materialPairsList(c.material_pairs);
  d["restitution"] = c.restitution;
  d["damping_ratio"] = c.damping_ratio;
  d["textbook_damping_ratio"] = c.textbook_damping_ratio;
  d["textbook_restitution"] = c.textbook_restitution;
  d["contact_time"] = step.contact_time;
  d["dt"] = step.dt;
  d["dt_source"] = c.dt_given ? "given" : "dt_fraction * t_c";
  d["dt_limit"] = step.limit;
  d["limiting_pair"] = step.limiting_pair;
  d["end_time"] = c.end_time;
  d["steps"] = c.steps;
  d["nominal_particle_steps_per_s"] = c.nominal_rate;
  d["run_time_estimate_s"] = c.run_time_estimate;
  d["bed_structure"] = py::none();
  if (scene.def.bed.present) {
    if (const auto bed = checkBedStructure(scene.def, prepare_bed)) {
      py::dict structure = jsonToPython(bedStructureJson(bed->structure));
      structure["from_cache"] = bed->from_cache;
      d["bed_structure"] = structure;
    }
  }
  return d;
}

}  // namespace

void bindScene(py::module_& m) {
  py::class_<PyScene>(m, "Scene", "A scene: a file read and checked, with values set on it")
      .def_static(
          "load",
          [](const std::string& path) {
            PyScene s;
            s.path = path;
            s.def = s.read({});
            return s;
          },
          py::arg("path"), "Reads and checks a scene file (ValueError with file:line:column if bad)")
      .def_static(
          "from_yaml",
          [](const std::string& text) {
            PyScene s;
            s.text = text;
            s.def = s.read({});
            return s;
          },
          py::arg("text"), "Reads and checks a scene given as YAML text")
      .def(
          "set",
          [](PyScene& s, const std::string& key, const py::handle& value) -> PyScene& {
            std::vector<std::string> sets = s.sets;
            sets.push_back(key + "=" + yamlText(value));
            s.def = s.read(sets);  // throws, leaving the scene as it was
            s.sets = std::move(sets);
            return s;
          },
          py::arg("key"), py::arg("value"), py::return_value_policy::reference_internal,
          "Sets one value, as --set KEY=VALUE does (ValueError with its message if bad); returns the scene")
      .def("check", &checkDict, py::arg("bed") = false,
           "What `crater check` reports, as a dict (bed=True prepares the bed for its structure)")
      .def("copy", [](const PyScene& s) { return s; }, "An independent copy")
      .def_property_readonly("name", [](const PyScene& s) { return s.def.name; })
      .def_property_readonly("path", [](const PyScene& s) { return s.path; })
      .def_property_readonly("sets", [](const PyScene& s) { return s.sets; },
                             "The KEY=VALUE overrides set so far, in order")
      .def_property_readonly("yaml", [](const PyScene& s) { return writeScene(s.def); },
                             "The scene as run (every default filled in), as YAML text")
      .def_property_readonly("end_time", [](const PyScene& s) { return s.def.time.end; },
                             "time.end [s]")
      .def_property_readonly("output_interval", [](const PyScene& s) { return s.def.output.interval; },
                             "output.interval: the tables' and stored states' spacing [s]")
      .def("__repr__", [](const PyScene& s) {
        return "<crater.Scene " + s.def.name + (s.path.empty() ? "" : " from " + s.path) + ", " +
               std::to_string(s.sets.size()) + " values set>";
      });
}

}  // namespace crater::python
