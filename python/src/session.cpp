// ballast.Simulation: a scene's run driven from Python (run::Session). Steps run in chunks without the
// GIL; between chunks the signals are checked (Ctrl-C: the history is written, a checkpoint too, then
// KeyboardInterrupt) and the callbacks due are called with the GIL held, as YADE's PyRunner, at every
// step that is a multiple of their period. Chunks grow while a chunk takes under 25 ms, so the loop's
// own cost stays far below a step's and Ctrl-C answers within 0.2 s (a chunk halves above 100 ms).
#include "bindings.hpp"
#include "scene.hpp"
#include "session.hpp"

#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>

namespace ballast::python {

run::Session& PySession::session() {
  if (busy) throw std::runtime_error("the simulation is stepping (in another thread); wait for it to return");
  return *session_;
}

namespace {

using Clock = std::chrono::steady_clock;

run::RunControl controlOf(const std::string& checkpoint, std::int64_t every, double minutes, bool progress) {
  if (every < 0 || minutes < 0) throw py::value_error("checkpoint_every and checkpoint_minutes must be >= 0");
  run::RunControl c;
  c.command = "python";
  c.checkpoint = checkpoint;
  c.checkpointEvery = every;
  c.checkpointMinutes = minutes;
  c.progress = progress ? stderr : nullptr;
  return c;
}

std::string pathOr(const py::object& o, const std::string& fallback) {
  if (o.is_none()) return fallback;
  return py::module_::import("os").attr("fspath")(o).cast<std::string>();
}

enum class Until { Steps, StageEnd, RunEnd };

struct BusyGuard {
  explicit BusyGuard(PySession& p) : p_(p) { p_.busy = true; }
  ~BusyGuard() { p_.busy = false; }
  PySession& p_;
};

std::int64_t loop(const py::object& self, std::int64_t n, Until until) {
  PySession& p = self.cast<PySession&>();
  run::Session& s = p.session();
  if (n < 0) throw py::value_error("steps must be >= 0");
  const int stage0 = s.stage();
  std::int64_t total = 0, chunk = 1;
  while (!s.finished() && !s.interrupted()) {
    if (until == Until::Steps && total >= n) break;
    if (until == Until::StageEnd && s.stage() != stage0) break;
    std::int64_t k = until == Until::Steps ? std::min(chunk, n - total) : chunk;
    const std::int64_t now = s.simulation().stepCount();
    for (const Callback& c : p.callbacks) k = std::min(k, c.every - now % c.every);  // up to the next call
    const auto t0 = Clock::now();
    std::int64_t done = 0;
    {
      BusyGuard busy(p);
      py::gil_scoped_release release;
      done = s.step(k, until == Until::StageEnd);
    }
    total += done;
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    if (seconds < 0.025) chunk = std::min<std::int64_t>(2 * chunk, 1 << 20);
    else if (seconds > 0.1) chunk = std::max<std::int64_t>(1, chunk / 2);
    if (PyErr_CheckSignals() != 0) {
      py::error_already_set interrupt;  // taken off the interpreter while the outputs are written
      s.flushHistory();
      if (!p.checkpointPath().empty()) s.writeCheckpoint(p.checkpointPath());
      throw interrupt;
    }
    if (done == 0) break;
    const std::int64_t step = s.simulation().stepCount();
    const std::vector<Callback> due = p.callbacks;  // a callback may add or remove callbacks
    for (const Callback& c : due)
      if (step % c.every == 0) c.fn(self);
  }
  return total;
}

py::dict stageRecord(const run::StageRecord& r) {
  py::dict d;
  d["name"] = r.name;
  d["simulated_time"] = r.simulatedTime;
  d["steps"] = r.steps;
  d["wall_seconds"] = r.wallSeconds;
  d["grains"] = r.grains;
  d["removed"] = r.removed;
  d["stop"] = solver::stopReasonName(r.reason);
  py::dict times;
  for (size_t k = 0; k < solver::kStageCount; ++k) times[solver::stageName(static_cast<solver::Stage>(k))] = r.times.seconds[k];
  d["stage_seconds"] = times;
  return d;
}

py::list stageRecords(const std::vector<run::StageRecord>& v) {
  py::list l;
  for (const run::StageRecord& r : v) l.append(stageRecord(r));
  return l;
}

}  // namespace

void bindSession(py::module_& m) {
  py::class_<PySession> c(m, "Simulation",
                          "A scene's run driven from Python: steps, stages, callbacks, state as numpy arrays, checkpoints");
  c.def(py::init([](const py::object& scene, const py::object& out, int threads, const py::object& seed, const py::object& grains,
                    const py::object& checkpoint, std::int64_t every, double minutes, bool progress) {
          std::shared_ptr<const run::Scene> sc = sceneOf(scene, seed, grains);
          if (threads < 0 || threads > 256) throw py::value_error("threads: expected 0 (the scene's) or 1..256");
          // The command line's defaults: the scene file's name without extension, OUT/restart.ckpt.
          const std::string outDir = pathOr(out, std::filesystem::path(sc->file).stem().string());
          const std::string ckpt = pathOr(checkpoint, (std::filesystem::path(outDir) / "restart.ckpt").string());
          const run::RunControl control = controlOf(ckpt, every, minutes, progress);
          std::unique_ptr<run::Session> s;
          {
            py::gil_scoped_release release;  // placement of a fill may take a while
            s = run::Session::start(*sc, outDir, threads, control);
          }
          return std::make_unique<PySession>(std::move(s), ckpt);
        }),
        py::arg("scene"), py::arg("out") = py::none(), py::arg("threads") = 0, py::arg("seed") = py::none(),
        py::arg("grains") = py::none(), py::arg("checkpoint") = py::none(), py::arg("checkpoint_every") = 0,
        py::arg("checkpoint_minutes") = 10.0, py::arg("progress") = false,
        "Builds the scene (a Scene, a dict, or a TOML file's path) into `out` (default: the scene file's name "
        "without extension) and begins its first stage; as `ballast run SCENE --out OUT`");
  c.def_static("restart", [](const py::object& path, const py::object& out, int threads, const py::object& scene,
                             const py::object& checkpoint, std::int64_t every, double minutes, bool progress) {
         const std::string file = pathOr(path, "");
         run::RestartOptions o;
         o.outDir = pathOr(out, "");
         o.threads = threads;
         if (!scene.is_none()) o.scene = *sceneOf(scene, py::none(), py::none());
         const std::string ckpt = pathOr(checkpoint, file);
         const run::RunControl control = controlOf(ckpt, every, minutes, progress);
         std::unique_ptr<run::Session> s;
         {
           py::gil_scoped_release release;
           s = run::Session::restart(file, o, control);
         }
         return std::make_unique<PySession>(std::move(s), ckpt);
       },
       py::arg("checkpoint"), py::arg("out") = py::none(), py::arg("threads") = 0, py::arg("scene") = py::none(),
       py::arg("checkpoint_path") = py::none(), py::arg("checkpoint_every") = 0, py::arg("checkpoint_minutes") = 10.0,
       py::arg("progress") = false,
       "Continues a checkpoint (of `ballast run`, `ballast oedometer` or a Simulation) at its step; as `ballast run --restart`");

  c.def("step", [](const py::object& self, std::int64_t n) { return loop(self, n, Until::Steps); }, py::arg("n") = 1,
        "Up to n steps (fewer when the run finishes); stages end and begin on the way as the scene says. Returns the steps made");
  c.def("run_stage", [](const py::object& self) {
         PySession& p = self.cast<PySession&>();
         const size_t before = p.session().stages().size();
         loop(self, 0, Until::StageEnd);
         const auto& st = p.session().stages();
         return st.size() > before ? py::object(stageRecord(st.back())) : py::object(py::none());
       },
       "The stage under way to its stop; returns its record (name, steps, simulated_time, stop, ...)");
  c.def("run", [](const py::object& self) {
         loop(self, 0, Until::RunEnd);
         return stageRecords(self.cast<PySession&>().session().stages());
       },
       "Every stage left, then the run's outputs (final state, report); returns the stage records");
  c.def("add_callback", [](PySession& p, const py::object& fn, std::int64_t every) {
         if (every < 1) throw py::value_error("every: must be >= 1");
         if (!PyCallable_Check(fn.ptr())) throw py::type_error("callback: expected a callable taking the simulation");
         p.callbacks.push_back({fn, every, p.nextCallback});
         return p.nextCallback++;
       },
       py::arg("fn"), py::arg("every") = 1,
       "Calls fn(sim) after every step whose number is a multiple of `every` (YADE's PyRunner iterPeriod); returns an id");
  c.def("remove_callback", [](PySession& p, int id) {
    const auto it = std::find_if(p.callbacks.begin(), p.callbacks.end(), [&](const Callback& cb) { return cb.id == id; });
    if (it == p.callbacks.end()) throw py::key_error("no callback " + std::to_string(id));
    p.callbacks.erase(it);
  });
  c.def("checkpoint", [](PySession& p, const py::object& path) {
         const std::string file = pathOr(path, p.checkpointPath());
         if (file.empty()) throw py::value_error("checkpoint: give a path");
         p.session().writeCheckpoint(file);
         return file;
       },
       py::arg("path") = py::none(), "Writes a checkpoint of this step (default: the run's checkpoint file); returns its path");
  c.def("flush", [](PySession& p) { p.session().flushHistory(); }, "Writes the history so far to its file");

  c.def_property_readonly("finished", [](PySession& p) { return p.session().finished(); });
  c.def_property_readonly("stage", [](PySession& p) { return p.session().stage(); }, "Index of the stage under way");
  c.def_property_readonly("stage_name", [](PySession& p) {
    run::Session& s = p.session();
    return s.scene().stages[static_cast<size_t>(s.stage())].name;
  });
  c.def_property_readonly("stages", [](PySession& p) { return stageRecords(p.session().stages()); }, "Finished stages");
  c.def_property_readonly("out_dir", [](PySession& p) { return p.session().outDir(); });
  c.def_property_readonly("scene", [](PySession& p) {
    return SceneHandle{std::make_shared<const run::Scene>(p.session().scene())};
  });
  c.def_property_readonly("history_text", [](PySession& p) { return p.session().historyText(); }, "history.csv so far");
  c.def("__repr__", [](PySession& p) {
    run::Session& s = p.session();
    return "Simulation('" + s.scene().file + "', step " + std::to_string(s.simulation().stepCount()) + ", stage '" +
           s.scene().stages[static_cast<size_t>(s.stage())].name + "'" + (s.finished() ? ", finished" : "") + ")";
  });
  bindSessionState(m, c);
}

}  // namespace ballast::python
