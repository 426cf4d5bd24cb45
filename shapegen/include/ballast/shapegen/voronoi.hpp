// Section 2 of the paper: nuclei placed at random with a minimal mutual distance in a cube around
// C0 = (0,0,0), and the Voronoi cell of C0.
#pragma once

#include "ballast/geom/polyhedron.hpp"
#include "ballast/shapegen/random.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace ballast::shapegen {

// Invalid generator parameters, or a cell that reaches the cube (the cube is too small for l_min).
class GeneratorError : public std::runtime_error {
 public:
  explicit GeneratorError(const std::string& what) : std::runtime_error(what) {}
};

struct NucleiParams {
  double boxSide = 5.0;  // side of the cube centred on C0
  double lMin = 0.75;    // a trial nucleus is accepted when farther than lMin from every earlier one
  int trials = 500;      // stop after this many rejections in a row
};

// Throws GeneratorError naming the parameter when it is out of range: boxSide and lMin finite and > 0,
// boxSide / lMin <= 50 (beyond that a cube holds ~10^5 nuclei per grain), trials >= 1.
void validate(const NucleiParams& p);

// Nuclei in acceptance order, nuclei[0] == C0 = (0,0,0). Each trial draws x, y, z (in that order)
// uniformly in [-boxSide/2, boxSide/2). The distance test uses a uniform grid, so a trial costs O(1).
std::vector<geom::Vec3> generateNuclei(const NucleiParams& p, Rng& rng);

struct VoronoiCell {
  geom::ConvexPolyhedron cell;    // the Voronoi cell of nuclei[0] = C0 (faces counter-clockwise from outside)
  std::vector<int> faceNucleus;   // per face of `cell`: the nucleus whose bisector plane with C0 it lies on
};

// The Voronoi cell of C0 = (0,0,0) among `nuclei` (nuclei[0] must be C0): the cube of side boxSide
// clipped by the bisector half-spaces of C0 and the other nuclei, nearest first, stopping once no
// further bisector can reach the cell. Throws GeneratorError when a face of the cube survives, i.e. the
// cell would be truncated by the cube.
VoronoiCell voronoiCellOfOrigin(const std::vector<geom::Vec3>& nuclei, double boxSide);

// Reference construction from CGAL's Delaunay triangulation (the cell's vertices are the circumcentres
// of the tetrahedra incident to C0); for tests. Same cell as voronoiCellOfOrigin up to round-off.
geom::ConvexPolyhedron voronoiCellOfOriginDelaunay(const std::vector<geom::Vec3>& nuclei);

}  // namespace ballast::shapegen
