// What the files of the module share: the binding functions of each topic and the conversions between
// Eigen values and numpy arrays (always copies: the arrays a script gets stay valid while the
// simulation steps on).
#pragma once

#include "ballast/geom/types.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <span>
#include <string>
#include <vector>

namespace ballast::python {

namespace py = pybind11;
using geom::Vec3;

void bindErrors(py::module_& m);
void bindGeom(py::module_& m);
void bindShapegen(py::module_& m);
void bindScene(py::module_& m);
void bindSession(py::module_& m);
void bindCommand(py::module_& m);

// (n, 3) array of vectors.
py::array_t<double> vectors(std::span<const Vec3> v);
py::array_t<double> vector(const Vec3& v);
py::array_t<double> matrix(const geom::Mat3& m);
// A 3-vector from any sequence of three numbers; ValueError naming `what` otherwise.
Vec3 toVec3(const py::handle& h, const char* what);
// (n, 3) points from an array-like.
std::vector<Vec3> toVec3s(const py::handle& h, const char* what);

template <class T>
py::array_t<T> array(std::span<const T> v) {
  py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

}  // namespace ballast::python
