// shapegen: shape libraries of Voronoi grains (the paper's section 2), their files and exports, and
// their statistics as numpy arrays.
#include "bindings.hpp"

#include "ballast/base/errors.hpp"
#include "ballast/io/shape_library.hpp"
#include "ballast/shapegen/generator.hpp"
#include "ballast/shapegen/statistics.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include <memory>
#include <optional>

namespace ballast::python {
namespace {

using shapegen::ShapeLibrary;

shapegen::Range toRange(const py::handle& h, const char* what) {
  const auto v = h.cast<std::vector<double>>();
  if (v.size() != 2) throw py::value_error(std::string(what) + ": expected [min, max]");
  return {v[0], v[1]};
}

// Statistics take ~100 us a grain (the sieve size): computed once per library object.
struct Library {
  ShapeLibrary lib;
  std::optional<shapegen::LibraryStats> stats;
  const shapegen::LibraryStats& statistics() {
    if (!stats) {
      py::gil_scoped_release release;
      stats = shapegen::libraryStats(lib);
    }
    return *stats;
  }
};

py::dict summaryDict(const shapegen::Summary& s) {
  py::dict d;
  d["count"] = s.count, d["mean"] = s.mean, d["sd"] = s.sd, d["min"] = s.min, d["max"] = s.max;
  return d;
}

}  // namespace

void bindShapegen(py::module_& m) {
  py::class_<shapegen::Grain>(m, "Grain", "A library grain: its shape in the principal frame and how it was made")
      .def_readonly("shape", &shapegen::Grain::shape)
      .def_readonly("placed", &shapegen::Grain::placed, "Pose mapping the principal-frame shape onto the generated cell")
      .def_property_readonly("scale", [](const shapegen::Grain& g) { return vector(g.scale); })
      .def_readonly("cell_volume", &shapegen::Grain::cellVolume)
      .def_property_readonly("volume", [](const shapegen::Grain& g) { return g.mass.volume; })
      .def_property_readonly("inertia", [](const shapegen::Grain& g) { return matrix(g.mass.inertia); },
                             "Principal inertia per unit density (diagonal)");

  py::class_<Library, std::shared_ptr<Library>>(m, "ShapeLibrary", "A library of Voronoi grain shapes (docs/shape-library.md)")
      .def_static("generate", [](int count, std::uint64_t seed, double box, double lmin, int trials, const py::object& scale,
                                 const py::object& sx, const py::object& sy, const py::object& sz) {
             shapegen::GeneratorParams p;
             p.nuclei.boxSide = box, p.nuclei.lMin = lmin, p.nuclei.trials = trials;
             if (!scale.is_none()) p.scale.fill(toRange(scale, "scale"));
             const py::object axes[3] = {sx, sy, sz};
             const char* names[3] = {"scale_x", "scale_y", "scale_z"};
             for (int i = 0; i < 3; ++i)
               if (!axes[i].is_none()) p.scale[i] = toRange(axes[i], names[i]);
             shapegen::validate(p);
             if (count < 1) throw InputError("count", 0, "must be >= 1 (got " + std::to_string(count) + ")");
             auto l = std::make_shared<Library>();
             py::gil_scoped_release release;
             l->lib = shapegen::generateLibrary(p, seed, count);
             return l;
           }, py::arg("count"), py::arg("seed") = 1, py::arg("box") = 5.0, py::arg("lmin") = 0.75, py::arg("trials") = 500,
           py::arg("scale") = py::none(), py::arg("scale_x") = py::none(), py::arg("scale_y") = py::none(),
           py::arg("scale_z") = py::none(),
           "Grains 0..count-1 of the seed: nuclei in a cube of side `box` at least `lmin` apart (`trials` rejections "
           "in a row end it), the Voronoi cell of C0 scaled by factors uniform in [min, max] per axis (`scale` for all "
           "three, default [0.030, 0.045]), rotated uniformly at random, in its principal frame")
      .def_static("load", [](const std::filesystem::path& path) {
             auto l = std::make_shared<Library>();
             l->lib = io::readShapeLibrary(path.string());
             return l;
           }, py::arg("path"))
      .def("save", [](const Library& l, const std::filesystem::path& path) { io::writeShapeLibrary(path.string(), l.lib); }, py::arg("path"))
      .def("write_yade", [](const Library& l, const std::filesystem::path& path) { io::writeShapeLibraryYade(path.string(), l.lib); }, py::arg("path"))
      .def("write_vtu", [](Library& l, const std::filesystem::path& path, const std::string& colorBy) {
             const auto stat = shapegen::statFromName(colorBy);
             if (!stat) throw py::value_error("color_by: unknown statistic '" + colorBy + "'");
             io::writeShapeLibraryVtu(path.string(), l.lib, l.statistics(), *stat);
           }, py::arg("path"), py::arg("color_by") = "equivalent_diameter")
      .def("write_stats_json", [](Library& l, const std::filesystem::path& path) { io::writeStatsJson(path.string(), l.lib, l.statistics()); },
           py::arg("path"))
      .def("__len__", [](const Library& l) { return l.lib.grains.size(); })
      .def("__getitem__", [](const Library& l, py::ssize_t i) {
        const auto n = static_cast<py::ssize_t>(l.lib.grains.size());
        if (i < 0) i += n;
        if (i < 0 || i >= n) throw py::index_error("grain " + std::to_string(i) + " of " + std::to_string(n));
        return l.lib.grains[static_cast<size_t>(i)];
      })
      .def_property_readonly("seed", [](const Library& l) { return l.lib.seed; })
      .def_property_readonly("params", [](const Library& l) {
        const shapegen::GeneratorParams& p = l.lib.params;
        py::dict d;
        d["box"] = p.nuclei.boxSide, d["lmin"] = p.nuclei.lMin, d["trials"] = p.nuclei.trials;
        const char* names[3] = {"scale_x", "scale_y", "scale_z"};
        for (int i = 0; i < 3; ++i) d[names[i]] = py::make_tuple(p.scale[i].min, p.scale[i].max);
        return d;
      })
      .def("statistics", [](Library& l) {
             const shapegen::LibraryStats& s = l.statistics();
             py::dict d;
             for (shapegen::Stat st : shapegen::allStats()) {
               std::vector<double> v;
               for (const shapegen::GrainStats& g : s.grains) v.push_back(shapegen::statValue(g, st));
               d[py::str(std::string(shapegen::statName(st)))] = array<double>(v);
             }
             return d;
           }, "Per grain, each statistic (docs/shape-library.md) as a numpy array, in the library's order")
      .def("summary", [](Library& l) {
             const shapegen::LibraryStats& s = l.statistics();
             py::dict d;
             for (shapegen::Stat st : shapegen::allStats()) d[py::str(std::string(shapegen::statName(st)))] = summaryDict(s[st]);
             return d;
           }, "Per statistic: count, mean, sample sd, min, max")
      .def("__repr__", [](const Library& l) {
        return "ShapeLibrary(" + std::to_string(l.lib.grains.size()) + " grains, seed " + std::to_string(l.lib.seed) + ")";
      });
}

}  // namespace ballast::python
