// The extension ballast._ballast; the package around it (python/ballast/) adds what is plain Python:
// scenes from dicts, reading run folders, the oedometer's results.
#include "bindings.hpp"

namespace ballast::python {

py::array_t<double> vectors(std::span<const Vec3> v) {
  py::array_t<double> a({static_cast<py::ssize_t>(v.size()), py::ssize_t{3}});
  double* p = a.mutable_data();
  for (const Vec3& x : v) *p++ = x.x(), *p++ = x.y(), *p++ = x.z();
  return a;
}

py::array_t<double> vector(const Vec3& v) { return vectors(std::span<const Vec3>(&v, 1)).reshape({3}); }

py::array_t<double> matrix(const geom::Mat3& m) {
  py::array_t<double> a({py::ssize_t{3}, py::ssize_t{3}});
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a.mutable_at(i, j) = m(i, j);
  return a;
}

std::vector<Vec3> toVec3s(const py::handle& h, const char* what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
  if (!a || (a.ndim() != 2 && !(a.ndim() == 1 && a.shape(0) == 3)) || a.shape(a.ndim() - 1) != 3)
    throw py::value_error(std::string(what) + ": expected an array of shape (n, 3)");
  const py::ssize_t n = a.ndim() == 2 ? a.shape(0) : 1;
  std::vector<Vec3> out(static_cast<size_t>(n));
  const double* p = a.data();
  for (Vec3& v : out) v = Vec3(p[0], p[1], p[2]), p += 3;
  return out;
}

Vec3 toVec3(const py::handle& h, const char* what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
  if (!a || a.size() != 3 || a.ndim() != 1) throw py::value_error(std::string(what) + ": expected three numbers");
  return Vec3(a.at(0), a.at(1), a.at(2));
}

}  // namespace ballast::python

PYBIND11_MODULE(_ballast, m) {
  using namespace ballast::python;
  m.doc() = "ballast: DEM of railway ballast with convex polyhedral grains (docs/python.md)";
  m.attr("__version__") = BALLAST_VERSION;
  bindErrors(m);
  bindGeom(m);
  bindShapegen(m);
  bindScene(m);
  bindSession(m);
  bindCommand(m);
}
