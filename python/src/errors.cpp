// The library's errors as Python exceptions with the CLI's messages: InputError (a ValueError) reads
// "FILE:LINE: 'key': what is wrong" and carries .file and .line; OutputError is an OSError; the shape
// generator's and the geometry kernel's refusals are InputError and GeometryError (both ValueError).
#include "bindings.hpp"

#include "ballast/base/errors.hpp"
#include "ballast/shapegen/voronoi.hpp"

#include <filesystem>

namespace ballast::python {

void bindErrors(py::module_& m) {
  // Handles, not objects: the classes live as long as the interpreter and are never released by a C++
  // destructor running after it has finalised.
  static const py::handle inputError =
      PyErr_NewExceptionWithDoc("ballast.InputError", "Malformed input: str() is the CLI's message FILE:LINE: 'key': ...",
                                PyExc_ValueError, nullptr);
  static const py::handle outputError =
      PyErr_NewExceptionWithDoc("ballast.OutputError", "A file that cannot be written", PyExc_OSError, nullptr);
  static const py::handle geometryError = PyErr_NewExceptionWithDoc(
      "ballast.GeometryError", "Invalid geometric input (too few points, coplanar, not finite)", PyExc_ValueError, nullptr);
  m.attr("InputError") = inputError;
  m.attr("OutputError") = outputError;
  m.attr("GeometryError") = geometryError;
  py::register_exception_translator([](std::exception_ptr p) {
    auto raise = [](const py::handle& type, const std::string& message, const char* file, int line) {
      py::object e = type(message);
      e.attr("file") = file ? py::object(py::str(file)) : py::object(py::none());
      e.attr("line") = line;
      PyErr_SetObject(type.ptr(), e.ptr());
    };
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise(inputError, e.what(), e.file().c_str(), e.line());
    } catch (const shapegen::GeneratorError& e) {
      raise(inputError, e.what(), nullptr, 0);
    } catch (const geom::GeomError& e) {
      raise(geometryError, e.what(), nullptr, 0);
    } catch (const OutputError& e) {
      PyErr_SetString(outputError.ptr(), e.what());
    } catch (const std::filesystem::filesystem_error& e) {
      PyErr_SetString(outputError.ptr(), e.what());
    }
  });
}

}  // namespace ballast::python
