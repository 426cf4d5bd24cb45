// The vertices of each grain of a YADE text-polyhedra file (the shipped packing), read by io's reader.
// Each grain is then the hull of its vertices; the benchmarks merge YADE's 9-digit faces within 1e-7.
#pragma once

#include "ballast/io/yade_text.hpp"

#include <string>
#include <vector>

namespace ballast::bench {

inline std::vector<std::vector<geom::Vec3>> yadeVertices(const std::string& path) {
  std::vector<std::vector<geom::Vec3>> out;
  for (io::YadePolyhedron& p : io::readYadeText(path)) out.push_back(std::move(p.vertices));
  return out;
}

}  // namespace ballast::bench
