// Reference Voronoi cell from CGAL's Delaunay triangulation, to cross-check the clipping construction.
#include "ballast/shapegen/voronoi.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <iterator>

namespace ballast::shapegen {

geom::ConvexPolyhedron voronoiCellOfOriginDelaunay(const std::vector<geom::Vec3>& nuclei) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Delaunay = CGAL::Delaunay_triangulation_3<K>;
  if (nuclei.empty() || nuclei[0] != geom::Vec3::Zero()) throw GeneratorError("nuclei[0] must be C0 = (0,0,0)");
  Delaunay dt;
  const Delaunay::Vertex_handle c0 = dt.insert(K::Point_3(0, 0, 0));
  for (size_t i = 1; i < nuclei.size(); ++i) dt.insert(K::Point_3(nuclei[i].x(), nuclei[i].y(), nuclei[i].z()));
  std::vector<Delaunay::Cell_handle> cells;
  dt.incident_cells(c0, std::back_inserter(cells));
  std::vector<geom::Vec3> centres;
  for (const auto& c : cells) {
    if (dt.is_infinite(c)) throw GeneratorError("the Voronoi cell of C0 is unbounded");
    const K::Point_3 p = CGAL::circumcenter(c->vertex(0)->point(), c->vertex(1)->point(), c->vertex(2)->point(),
                                            c->vertex(3)->point());
    centres.emplace_back(p.x(), p.y(), p.z());
  }
  return geom::convexHull(centres, 1e-9);
}

}  // namespace ballast::shapegen
