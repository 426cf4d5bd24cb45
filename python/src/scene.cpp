// Scenes: a TOML scene file, or scene text (what a dict becomes, ballast/scene.py), read by the scene
// reader itself, so a scene built in Python means exactly what the same TOML means and is refused with
// the same messages. The oedometer presets' scene texts.
#include "bindings.hpp"
#include "scene.hpp"

#include "ballast/run/oedometer.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include <stdexcept>

namespace ballast::python {

run::SceneOverrides overridesOf(const py::object& seed, const py::object& grains, bool noVibration) {
  run::SceneOverrides o;
  o.noVibration = noVibration;
  if (!seed.is_none()) o.seed = seed.cast<std::uint64_t>();
  if (!grains.is_none()) {
    const int g = grains.cast<int>();
    if (g < 1) throw py::value_error("grains: must be >= 1");
    o.grains = g;
  }
  return o;
}

std::shared_ptr<const run::Scene> sceneOf(const py::object& o, const py::object& seed, const py::object& grains) {
  if (py::isinstance<SceneHandle>(o)) {
    const auto& h = o.cast<const SceneHandle&>();
    if (seed.is_none() && grains.is_none()) return h.scene;
    // Overrides apply to the text, as the command line's do.
    return std::make_shared<const run::Scene>(
        run::parseScene(h.scene->text, h.scene->file, h.scene->baseDir, overridesOf(seed, grains)));
  }
  if (py::isinstance<py::dict>(o)) {
    const py::object fromDict = py::module_::import("ballast.scene").attr("from_dict");
    return sceneOf(fromDict(o), seed, grains);
  }
  const std::string path = py::module_::import("os").attr("fspath")(o).cast<std::string>();
  return std::make_shared<const run::Scene>(run::loadScene(path, overridesOf(seed, grains)));
}

void bindScene(py::module_& m) {
  py::class_<SceneHandle>(m, "Scene", "A scene as the scene reader reads it (docs/scene-format.md)")
      .def_static("load", [](const std::filesystem::path& path, const py::object& seed, const py::object& grains, bool noVibration) {
             return SceneHandle{std::make_shared<const run::Scene>(run::loadScene(path.string(), overridesOf(seed, grains, noVibration)))};
           }, py::arg("path"), py::arg("seed") = py::none(), py::arg("grains") = py::none(), py::arg("no_vibration") = false,
           "A TOML scene file; seed, grains and no_vibration as the command line's --seed, --grains and --no-vibration")
      .def_static("parse", [](const std::string& text, const std::string& name, const std::string& baseDir,
                              const py::object& seed, const py::object& grains, bool noVibration) {
             return SceneHandle{std::make_shared<const run::Scene>(
                 run::parseScene(text, name, baseDir, overridesOf(seed, grains, noVibration)))};
           }, py::arg("text"), py::arg("name") = "scene.toml", py::arg("base_dir") = ".", py::arg("seed") = py::none(),
           py::arg("grains") = py::none(), py::arg("no_vibration") = false, "Scene text as if read from a file `name` in `base_dir`")
      .def_property_readonly("file", [](const SceneHandle& s) { return s.scene->file; })
      .def_property_readonly("text", [](const SceneHandle& s) { return s.scene->text; }, "The TOML text")
      .def_property_readonly("base_dir", [](const SceneHandle& s) { return s.scene->baseDir; })
      .def_property_readonly("stages", [](const SceneHandle& s) {
        std::vector<std::string> n;
        for (const run::SceneStage& st : s.scene->stages) n.push_back(st.name);
        return n;
      })
      .def_property_readonly("walls", [](const SceneHandle& s) {
        std::vector<std::string> n;
        for (const run::SceneWall& w : s.scene->walls) n.push_back(w.spec.name);
        return n;
      })
      .def_property_readonly("materials", [](const SceneHandle& s) {
        std::vector<std::string> n;
        for (const solver::Material& mat : s.scene->materials) n.push_back(mat.name);
        return n;
      })
      .def_property_readonly("columns", [](const SceneHandle& s) {
        std::vector<std::string> n;
        for (const run::SceneColumn& c : s.scene->output.columns) n.push_back(c.name);
        return n;
      }, "The history's columns")
      .def("__repr__", [](const SceneHandle& s) {
        return "Scene('" + s.scene->file + "', " + std::to_string(s.scene->stages.size()) + " stages)";
      });

  m.def("oedometer_presets", &run::oedometerPresets, "Names of the built-in oedometer presets");
  m.def("oedometer_preset_text", [](const std::string& name) {
          try {
            return run::oedometerPresetScene(name);
          } catch (const std::invalid_argument& e) {
            throw InputError("preset", 0, e.what());
          }
        }, py::arg("preset"), "The scene text of a preset (examples/oedometer/PRESET.toml, built in)");
}

}  // namespace ballast::python
