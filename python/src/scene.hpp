// A scene shared between the Python objects that hold it, and how a Python value becomes one.
#pragma once

#include "ballast/run/scene.hpp"

#include <pybind11/pybind11.h>

#include <memory>

namespace ballast::python {

struct SceneHandle {
  std::shared_ptr<const run::Scene> scene;
};

// A Scene, a dict (through ballast.scene.from_dict) or a path of a TOML file; seed and grains (None or
// numbers) as the command line's --seed and --grains.
std::shared_ptr<const run::Scene> sceneOf(const pybind11::object& o, const pybind11::object& seed, const pybind11::object& grains);
run::SceneOverrides overridesOf(const pybind11::object& seed, const pybind11::object& grains, bool noVibration = false);

}  // namespace ballast::python
