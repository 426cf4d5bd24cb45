// The scene reader's state while it walks the TOML tree: the scene built so far and the names it knows.
// Its parts are in scene_reader.cpp (simulation, materials, walls, stages, output, report) and
// scene_grains.cpp (grains and fills).
#pragma once

#include "ballast/run/scene.hpp"
#include "toml_table.hpp"

#include <map>
#include <optional>
#include <string>

namespace ballast::run {

struct Parser {
  std::string file, baseDir;
  Scene scene;
  std::map<std::string, int> materials, walls, stages;

  std::string resolve(const std::string& p) const;
  // The resolved path of a file named by `key`; an error naming the key when it cannot be opened (a
  // malformed file is reported by its reader, naming that file and its line).
  std::string existing(Table& t, const std::string& key, const std::string& name) const;
  // Runs `read` on a file named by `key`; its errors keep naming that file and its line, and say which
  // key of which scene asked for it.
  template <class Read>
  void nested(Table& t, const std::string& key, Read&& read) const {
    try {
      read();
    } catch (const InputError& e) {
      const std::string what = e.what();
      const std::string prefix = e.line() > 0 ? e.file() + ":" + std::to_string(e.line()) + ": " : e.file() + ": ";
      const std::string message = what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
      throw InputError(e.file(), e.line(),
                       message + " (read for '" + t.path(key) + "' at " + file + ":" +
                           std::to_string(lineOf(*t.raw().get(key))) + ")");
    }
  }

  int material(Table& t, const std::string& key, const char* fallback = nullptr);
  int wallNamed(Table& t, const std::string& key);
  int stageNamed(Table& t, const std::string& key);
  // A number (constant) or a table {kind = "constant" | "table" | "half_sine" | "haversine", ...,
  // origin = "run" | "stage"}.
  std::optional<SceneFunction> timeFunction(Table& parent, const std::string& key);
  std::optional<solver::WallMotion> motion(Table& t);
  std::optional<SceneVibration> vibration(Table& parent);
  bool noVibration = false;  // --no-vibration: stages with a vibrating wall are left out
  SceneColumn column(Table& t, const toml::node& n, const std::string& name);

  void simulation(Table& root);
  void materialList(Table& root);
  void grains(Table& root);
  void fill(const toml::table& t, int index);
  void wallList(Table& root);
  void stageList(Table& root);
  void wallEntries(Table& root);  // walls' `enter` stages, once the stages are known
  void output(Table& root);
  void report(Table& root);
  void crushing(Table& root);
  void applyOverrides(const SceneOverrides& o);

  // [[walls]] tables whose `enter` names a stage, read after the stages.
  std::vector<std::pair<int, const toml::table*>> pendingEntries;
  // Stages whose `rest` names a wall: (stage, its rest table, the table's path), checked once the walls'
  // `enter` stages are known.
  struct PendingRest {
    int stage;
    const toml::table* rest;
    std::string path;
  };
  std::vector<PendingRest> pendingRests;
};

}  // namespace ballast::run
