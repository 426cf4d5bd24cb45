// The CSV history of a run: the scene's columns, a row every N steps, kept in memory as text and
// rewritten atomically, so the file on disk is always a complete prefix of the final one.
#pragma once

#include "ballast/run/scene.hpp"

#include <string>

namespace ballast::run {

// The value of one column now; `stage` is the index of the stage under way.
double columnValue(const SceneColumn& c, const solver::Simulation& sim, int stage);

class History {
 public:
  // Starts with the header line of `columns`, or continues `text` written before a restart.
  explicit History(const std::vector<SceneColumn>& columns);
  History(const std::vector<SceneColumn>& columns, std::string text);
  void record(const solver::Simulation& sim, int stage);
  // Writes the text to `path` (temporary name, then rename); OutputError when it cannot.
  void write(const std::string& path) const;
  const std::string& text() const { return text_; }
  bool readsGrains() const;  // a column of a single grain

 private:
  const std::vector<SceneColumn>& columns_;
  std::string text_;
};

}  // namespace ballast::run
