#include "ballast/shapegen/generator.hpp"

#include <cmath>
#include <sstream>

namespace ballast::shapegen {

using geom::Vec3;

void validate(const GeneratorParams& p) {
  validate(p.nuclei);
  const char* axis[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const Range& r = p.scale[a];
    std::ostringstream s;
    s << "scale range " << axis[a] << " [" << r.min << ", " << r.max << "]: ";
    if (!std::isfinite(r.min) || !std::isfinite(r.max)) throw GeneratorError(s.str() + "must be finite");
    if (!(r.min > 0.0)) throw GeneratorError(s.str() + "the minimum must be > 0");
    if (r.min > r.max) throw GeneratorError(s.str() + "is empty (minimum > maximum)");
  }
}

namespace {

std::vector<std::vector<int>> faceLists(const geom::ConvexPolyhedron& p) {
  std::vector<std::vector<int>> faces(p.faceCount());
  for (int f = 0; f < p.faceCount(); ++f) faces[f].assign(p.face(f).begin(), p.face(f).end());
  return faces;
}

}  // namespace

GrainDetail generateGrainDetail(const GeneratorParams& p, std::uint64_t seed, std::uint64_t index) {
  validate(p);
  Rng rng = grainStream(seed, index);
  GrainDetail d;
  d.nuclei = generateNuclei(p.nuclei, rng);
  d.cell = voronoiCellOfOrigin(d.nuclei, p.nuclei.boxSide);
  Grain& g = d.grain;
  for (int a = 0; a < 3; ++a) g.scale[a] = uniform(rng, p.scale[a].min, p.scale[a].max);
  d.rotation = uniformRotation(rng);
  g.cellVolume = geom::massProperties(d.cell.cell).volume;

  // Scale about C0, then rotate: an affine map keeps the faces, only the planes change.
  std::vector<Vec3> verts(d.cell.cell.vertices.begin(), d.cell.cell.vertices.end());
  for (Vec3& x : verts) x = d.rotation * x.cwiseProduct(g.scale);
  const auto faces = faceLists(d.cell.cell);
  const geom::PrincipalShape ps = geom::toPrincipalFrame(geom::fromFaces(verts, faces));
  // Planes rebuilt from the principal-frame vertices, exactly as a library reader rebuilds them.
  g.shape = geom::fromFaces(ps.shape.vertices, faces);
  g.mass = ps.mass;
  g.placed = ps.placed;
  return d;
}

Grain generateGrain(const GeneratorParams& p, std::uint64_t seed, std::uint64_t index) {
  return std::move(generateGrainDetail(p, seed, index).grain);
}

ShapeLibrary generateLibrary(const GeneratorParams& p, std::uint64_t seed, int count,
                             const std::function<void(int, int)>& progress) {
  validate(p);
  if (count < 1) throw GeneratorError("count = " + std::to_string(count) + ": must be >= 1");
  ShapeLibrary lib;
  lib.params = p;
  lib.seed = seed;
  lib.grains.reserve(count);
  for (int i = 0; i < count; ++i) {
    lib.grains.push_back(generateGrain(p, seed, static_cast<std::uint64_t>(i)));
    if (progress) progress(i + 1, count);
  }
  return lib;
}

}  // namespace ballast::shapegen
