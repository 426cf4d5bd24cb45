// A ConvexPolyhedron's arrays in one heap block: the layout, copies and moves.
#include "ballast/geom/polyhedron.hpp"

#include <algorithm>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>

namespace ballast::geom {
namespace {

// Nothing is destroyed element by element: the block is freed as bytes.
static_assert(std::is_trivially_destructible_v<Vec3> && std::is_trivially_destructible_v<Plane>);
static_assert(std::is_trivially_copyable_v<Edge> && std::is_trivially_copyable_v<ShapeIndex>);

// Byte offsets of the arrays: the 8-byte-aligned ones first, then the 2-byte ones, then the tags. The
// vertices and then the planes open the block: prefetch() (polyhedron.hpp) fetches that range.
struct Layout {
  size_t vertices, planes, edges, faceStart, vertexFaceStart, faceVertices, vertexFaces, faceNeighbour, faceTags, bytes;
};

Layout layout(const ShapeSizes& s) {
  const size_t nv = static_cast<size_t>(s.vertices), nf = static_cast<size_t>(s.faces);
  const size_t ne = static_cast<size_t>(s.entries), nedges = static_cast<size_t>(s.edges);
  Layout l{};
  size_t at = 0;
  l.vertices = at, at += nv * sizeof(Vec3);
  l.planes = at, at += nf * sizeof(Plane);
  l.edges = at, at += nedges * sizeof(Edge);
  l.faceStart = at, at += (nf + 1) * sizeof(ShapeOffset);
  l.vertexFaceStart = at, at += (nv + 1) * sizeof(ShapeOffset);
  l.faceVertices = at, at += ne * sizeof(ShapeIndex);
  l.vertexFaces = at, at += ne * sizeof(ShapeIndex);
  l.faceNeighbour = at, at += ne * sizeof(ShapeIndex);
  l.faceTags = at, at += s.tagged ? nf : 0;
  l.bytes = at;
  static_assert(alignof(Vec3) <= 8 && alignof(Plane) <= 8 && alignof(Edge) <= alignof(ShapeOffset) &&
                alignof(ShapeIndex) == alignof(ShapeOffset) && sizeof(Vec3) % 8 == 0 && sizeof(Plane) % 8 == 0 &&
                sizeof(Edge) % alignof(ShapeOffset) == 0);
  return l;
}

template <typename T>
std::span<T> at(std::byte* block, size_t offset, size_t n) {
  return {std::launder(reinterpret_cast<T*>(block + offset)), n};
}

}  // namespace

ConvexPolyhedron::ConvexPolyhedron(const ShapeSizes& s) {
  if (s.vertices < 0 || s.faces < 0 || s.entries < 0 || s.edges < 0) throw GeomError("negative shape sizes");
  const Layout l = layout(s);
  block_ = std::make_unique<std::byte[]>(l.bytes);  // zeroed: every index array starts at 0
  std::byte* b = block_.get();
  const size_t nv = static_cast<size_t>(s.vertices), nf = static_cast<size_t>(s.faces), ne = static_cast<size_t>(s.entries);
  Vec3* v = reinterpret_cast<Vec3*>(b + l.vertices);
  Plane* p = reinterpret_cast<Plane*>(b + l.planes);
  std::uninitialized_fill_n(v, nv, Vec3::Zero());
  std::uninitialized_value_construct_n(p, nf);
  std::uninitialized_value_construct_n(reinterpret_cast<Edge*>(b + l.edges), static_cast<size_t>(s.edges));
  vertices = at<const Vec3>(b, l.vertices, nv);
  planes = at<const Plane>(b, l.planes, nf);
  edges = at<const Edge>(b, l.edges, static_cast<size_t>(s.edges));
  faceStart = at<const ShapeOffset>(b, l.faceStart, nf + 1);
  vertexFaceStart = at<const ShapeOffset>(b, l.vertexFaceStart, nv + 1);
  faceVertices = at<const ShapeIndex>(b, l.faceVertices, ne);
  vertexFaces = at<const ShapeIndex>(b, l.vertexFaces, ne);
  faceNeighbour = at<const ShapeIndex>(b, l.faceNeighbour, ne);
  faceTags = at<const std::uint8_t>(b, l.faceTags, s.tagged ? nf : 0);
}

// A shape has a block exactly when it has face offsets (faceCount() + 1 of them).
size_t blockBytes(const ConvexPolyhedron& s) { return s.faceStart.empty() ? 0 : layout(s.sizes()).bytes; }

ShapeSizes ConvexPolyhedron::sizes() const {
  return {vertexCount(), faceCount(), static_cast<int>(faceVertices.size()), edgeCount(), !faceTags.empty()};
}

ConvexPolyhedron::Arrays ConvexPolyhedron::edit() {
  auto w = [](auto s) { return std::span(const_cast<std::remove_const_t<typename decltype(s)::element_type>*>(s.data()), s.size()); };
  return {w(vertices), w(faceStart), w(faceVertices), w(planes), w(edges), w(vertexFaceStart), w(vertexFaces), w(faceNeighbour), w(faceTags)};
}

ConvexPolyhedron::ConvexPolyhedron(const ConvexPolyhedron& o) : center(o.center), radius(o.radius) {
  if (!o.block_) return;
  ConvexPolyhedron c(o.sizes());
  Arrays a = c.edit();
  std::copy(o.vertices.begin(), o.vertices.end(), a.vertices.begin());
  std::copy(o.planes.begin(), o.planes.end(), a.planes.begin());
  std::copy(o.edges.begin(), o.edges.end(), a.edges.begin());
  std::copy(o.faceStart.begin(), o.faceStart.end(), a.faceStart.begin());
  std::copy(o.vertexFaceStart.begin(), o.vertexFaceStart.end(), a.vertexFaceStart.begin());
  std::copy(o.faceVertices.begin(), o.faceVertices.end(), a.faceVertices.begin());
  std::copy(o.vertexFaces.begin(), o.vertexFaces.end(), a.vertexFaces.begin());
  std::copy(o.faceNeighbour.begin(), o.faceNeighbour.end(), a.faceNeighbour.begin());
  std::copy(o.faceTags.begin(), o.faceTags.end(), a.faceTags.begin());
  c.center = o.center;
  c.radius = o.radius;
  take(c);
}

ConvexPolyhedron& ConvexPolyhedron::operator=(const ConvexPolyhedron& o) {
  if (this != &o) {
    ConvexPolyhedron c(o);
    take(c);
  }
  return *this;
}

ConvexPolyhedron::ConvexPolyhedron(ConvexPolyhedron&& o) noexcept { take(o); }

ConvexPolyhedron& ConvexPolyhedron::operator=(ConvexPolyhedron&& o) noexcept {
  if (this != &o) take(o);
  return *this;
}

// Takes o's block and views, leaving o empty (no views into a block it no longer owns).
void ConvexPolyhedron::take(ConvexPolyhedron& o) noexcept {
  block_ = std::move(o.block_);
  vertices = std::exchange(o.vertices, {});
  faceStart = std::exchange(o.faceStart, {});
  faceVertices = std::exchange(o.faceVertices, {});
  planes = std::exchange(o.planes, {});
  edges = std::exchange(o.edges, {});
  vertexFaceStart = std::exchange(o.vertexFaceStart, {});
  vertexFaces = std::exchange(o.vertexFaces, {});
  faceNeighbour = std::exchange(o.faceNeighbour, {});
  faceTags = std::exchange(o.faceTags, {});
  center = o.center;
  radius = o.radius;
}

}  // namespace ballast::geom
