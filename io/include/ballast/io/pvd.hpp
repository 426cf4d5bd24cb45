// ParaView collection (.pvd): a time series of .vtu files with the simulation time as the time value.
// The collection is rewritten (atomically) after every added snapshot, so it is valid whenever a run
// stops, and lists only snapshots that were completely written.
#pragma once

#include <string>
#include <vector>

namespace ballast::io {

class PvdCollection {
 public:
  // `path` is the .pvd file; snapshot files are named relative to its folder.
  explicit PvdCollection(std::string path);

  // Records `file` (a path relative to the .pvd's folder) at simulation time `time` and rewrites the
  // collection. Throws OutputError when it cannot be written.
  void add(double time, const std::string& file);

  const std::string& path() const { return path_; }
  size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    double time;
    std::string file;
  };
  std::string path_;
  std::vector<Entry> entries_;
};

}  // namespace ballast::io
