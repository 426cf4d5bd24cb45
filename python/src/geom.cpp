// geom: convex polyhedra (hull of points, boxes), their mass properties, poses, and the exact
// intersection of two posed polyhedra (volume, centroid, boundary-fit normal, boundary segments).
#include "bindings.hpp"

#include "ballast/geom/intersection.hpp"
#include "ballast/geom/polyhedron.hpp"

#include <pybind11/stl.h>

#include <cmath>

namespace ballast::python {
namespace {

using geom::ConvexPolyhedron;
using geom::Pose;

geom::Quat toQuat(const py::handle& h) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
  if (!a || a.size() != 4 || a.ndim() != 1) throw py::value_error("orientation: expected a quaternion [w, x, y, z]");
  const geom::Quat q(a.at(0), a.at(1), a.at(2), a.at(3));
  if (!(q.norm() > 0.0)) throw py::value_error("orientation: the quaternion is zero");
  return q;
}

Pose poseOf(const py::object& o) {
  if (o.is_none()) return Pose{};
  return o.cast<Pose>();
}

const char* normalSourceName(geom::NormalSource s) {
  switch (s) {
    case geom::NormalSource::None: return "none";
    case geom::NormalSource::BoundaryFit: return "boundary_fit";
    case geom::NormalSource::AreaWeighted: return "area_weighted";
    case geom::NormalSource::CentroidLine: return "centroid_line";
    case geom::NormalSource::Fixed: return "fixed";
  }
  return "?";
}

// Each face as an int32 array, whatever the index type it is held in (shapes: 16 bits).
template <typename Offset, typename Index>
py::list faceList(std::span<const Offset> start, std::span<const Index> verts, int count) {
  py::list faces;
  for (int f = 0; f < count; ++f) {
    const std::vector<int> face(verts.begin() + start[f], verts.begin() + start[f + 1]);
    faces.append(array(std::span<const int>(face)));
  }
  return faces;
}

}  // namespace

void bindGeom(py::module_& m) {
  py::class_<Pose>(m, "Pose", "Rigid pose x_world = q * x_local + t (q a unit quaternion [w, x, y, z])")
      .def(py::init([](const py::object& position, const py::object& orientation) {
             Pose p;
             if (!position.is_none()) p.t = toVec3(position, "position");
             if (!orientation.is_none()) {
               // A unit quaternion is kept as given (a body's orientation read back gives its pose's bits).
               const geom::Quat q = toQuat(orientation);
               p.q = std::abs(q.norm() - 1.0) <= 1e-12 ? q : q.normalized();
             }
             return p;
           }),
           py::arg("position") = py::none(), py::arg("orientation") = py::none())
      .def_property_readonly("position", [](const Pose& p) { return vector(p.t); })
      .def_property_readonly("orientation", [](const Pose& p) {
        py::array_t<double> a(4);
        auto r = a.mutable_unchecked<1>();
        r(0) = p.q.w(), r(1) = p.q.x(), r(2) = p.q.y(), r(3) = p.q.z();
        return a;
      })
      .def_property_readonly("rotation", [](const Pose& p) { return matrix(p.q.toRotationMatrix()); }, "3x3 rotation matrix")
      .def("apply", [](const Pose& p, const py::object& pts) {
             std::vector<Vec3> v = toVec3s(pts, "points");
             for (Vec3& x : v) x = p.apply(x);
             return vectors(v);
           }, "Local points (n, 3) to world coordinates")
      .def("inverse", &Pose::inverse)
      .def("__mul__", [](const Pose& a, const Pose& b) { return a * b; })
      .def("__repr__", [](const Pose& p) {
        return "Pose(position=[" + std::to_string(p.t.x()) + ", " + std::to_string(p.t.y()) + ", " + std::to_string(p.t.z()) +
               "], orientation=[" + std::to_string(p.q.w()) + ", " + std::to_string(p.q.x()) + ", " + std::to_string(p.q.y()) + ", " +
               std::to_string(p.q.z()) + "])";
      });

  py::class_<ConvexPolyhedron>(m, "ConvexPolyhedron", "A convex polyhedron: vertices, polygonal faces, outward unit normals")
      .def_static("from_vertices", [](const py::object& pts, double relTol) {
             const std::vector<Vec3> v = toVec3s(pts, "vertices");
             return geom::convexHull(v, relTol);
           }, py::arg("vertices"), py::arg("rel_tol") = 1e-12,
           "The convex hull of the points (n, 3); points within rel_tol x the cloud's extent of a face count as on it")
      .def_static("box", [](const py::object& size) { return geom::makeBox(toVec3(size, "size")); }, py::arg("size"),
                  "The box of edge lengths `size` centred on the origin")
      .def_property_readonly("vertices", [](const ConvexPolyhedron& p) { return vectors(p.vertices); })
      .def_property_readonly("faces", [](const ConvexPolyhedron& p) { return faceList<geom::ShapeOffset, geom::ShapeIndex>(p.faceStart, p.faceVertices, p.faceCount()); },
                             "Vertex indices of each face, counter-clockwise seen from outside")
      .def_property_readonly("normals", [](const ConvexPolyhedron& p) {
        std::vector<Vec3> n;
        for (const geom::Plane& pl : p.planes) n.push_back(pl.n);
        return vectors(n);
      }, "Outward unit normal of each face")
      .def_property_readonly("offsets", [](const ConvexPolyhedron& p) {
        std::vector<double> d;
        for (const geom::Plane& pl : p.planes) d.push_back(pl.d);
        return array<double>(d);
      }, "d of each face plane n.x = d")
      .def_property_readonly("vertex_count", &ConvexPolyhedron::vertexCount)
      .def_property_readonly("face_count", &ConvexPolyhedron::faceCount)
      .def_property_readonly("edge_count", &ConvexPolyhedron::edgeCount)
      .def_property_readonly("volume", [](const ConvexPolyhedron& p) { return geom::massProperties(p).volume; })
      .def_property_readonly("centroid", [](const ConvexPolyhedron& p) { return vector(geom::massProperties(p).centroid); })
      .def_property_readonly("inertia", [](const ConvexPolyhedron& p) { return matrix(geom::massProperties(p).inertia); },
                             "Inertia tensor about the centroid per unit density (Tonon 2004)")
      .def("principal", [](const ConvexPolyhedron& p) {
             geom::PrincipalShape s = geom::toPrincipalFrame(p);
             return py::make_tuple(std::move(s.shape), s.placed);
           }, "(shape in its principal frame, pose that maps it back onto this one)")
      .def("transformed", [](const ConvexPolyhedron& p, const Pose& pose) { return geom::transformed(p, pose); })
      .def("contains", [](const ConvexPolyhedron& p, const py::object& x, const py::object& pose) {
             return geom::contains(p, poseOf(pose), toVec3(x, "point"));
           }, py::arg("point"), py::arg("pose") = py::none())
      .def("__repr__", [](const ConvexPolyhedron& p) {
        return "ConvexPolyhedron(" + std::to_string(p.vertexCount()) + " vertices, " + std::to_string(p.faceCount()) + " faces)";
      });

  py::class_<geom::Intersection>(m, "Intersection", "The intersection of two posed convex polyhedra, world coordinates")
      .def_readonly("volume", &geom::Intersection::volume)
      .def_readonly("projected_area", &geom::Intersection::projectedArea,
                    "The overlap projected on the contact plane: its volume's growth per unit approach, m^2")
      .def_property_readonly("centroid", [](const geom::Intersection& i) { return vector(i.centroid); })
      .def_property_readonly("normal", [](const geom::Intersection& i) { return vector(i.normal); }, "Unit, from A towards B")
      .def_property_readonly("normal_source", [](const geom::Intersection& i) { return normalSourceName(i.normalSource); })
      .def_property_readonly("overlapping", &geom::Intersection::overlapping)
      .def_property_readonly("boundary", [](const geom::Intersection& i) {
        py::array_t<double> a({static_cast<py::ssize_t>(i.boundary.size()), py::ssize_t{2}, py::ssize_t{3}});
        auto r = a.mutable_unchecked<3>();
        for (size_t k = 0; k < i.boundary.size(); ++k)
          for (int c = 0; c < 3; ++c) r(k, 0, c) = i.boundary[k].p[c], r(k, 1, c) = i.boundary[k].q[c];
        return a;
      }, "Boundary segments (m, 2, 3): edges where a facet from A meets one from B")
      .def_property_readonly("vertices", [](const geom::Intersection& i) { return vectors(i.vertices); })
      .def_property_readonly("faces", [](const geom::Intersection& i) { return faceList<int, int>(std::span<const int>(i.faceStart), std::span<const int>(i.faceVertices), i.faceCount()); })
      .def_property_readonly("face_source", [](const geom::Intersection& i) {
        std::vector<int> s;
        for (geom::FaceSource f : i.faceSource) s.push_back(f == geom::FaceSource::A ? 0 : 1);
        return array<int>(s);
      }, "0 for a facet from A, 1 from B")
      .def("__repr__", [](const geom::Intersection& i) { return "Intersection(volume=" + std::to_string(i.volume) + ")"; });

  m.def("intersect", [](const ConvexPolyhedron& a, const py::object& pa, const ConvexPolyhedron& b, const py::object& pb,
                        const std::string& method) {
          geom::IntersectOptions o;
          if (method == "clip") o.method = geom::IntersectMethod::Clip;
          else if (method == "dual") o.method = geom::IntersectMethod::Dual;
          else throw py::value_error("method: expected 'clip' or 'dual', got '" + method + "'");
          const Pose posea = poseOf(pa), poseb = poseOf(pb);
          py::gil_scoped_release release;
          return geom::intersect(a, posea, b, poseb, o);
        }, py::arg("a"), py::arg("pose_a"), py::arg("b"), py::arg("pose_b"), py::arg("method") = "clip",
        "Exact intersection of a at pose_a with b at pose_b (None: identity): volume, centroid, normal, boundary");
}

}  // namespace ballast::python
