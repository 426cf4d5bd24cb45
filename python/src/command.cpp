// What `ballast run` and `ballast oedometer` do, as one call (run::execute): the same scenes, presets,
// defaults, checks and messages. Ctrl-C behaves as in the commands: while the run goes on without the
// GIL, SIGINT sets the runner's flag (Python's own handler cannot run), the runner writes its
// checkpoint and stops, and the call raises KeyboardInterrupt.
#include "bindings.hpp"
#include "scene.hpp"

#include "ballast/run/command.hpp"

#include <csignal>
#include <cstdio>
#include <filesystem>

namespace ballast::python {
namespace {

volatile std::sig_atomic_t interruptFlag = 0;

extern "C" void onInterrupt(int) { interruptFlag = 1; }

// Takes SIGINT for the length of a run when called from the main thread (only that one receives
// Python's signals), and gives it back.
class InterruptScope {
 public:
  InterruptScope() {
    interruptFlag = 0;
    const bool mainThread = py::module_::import("threading").attr("current_thread")().is(
        py::module_::import("threading").attr("main_thread")());
    if (mainThread) previous_ = std::signal(SIGINT, onInterrupt), taken_ = true;
  }
  ~InterruptScope() {
    if (taken_) std::signal(SIGINT, previous_);
  }
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  void (*previous_)(int) = SIG_DFL;
  bool taken_ = false;
};

std::string pathOr(const py::object& o) {
  if (o.is_none()) return "";
  return py::module_::import("os").attr("fspath")(o).cast<std::string>();
}

}  // namespace

void bindCommand(py::module_& m) {
  m.def("_execute", [](const std::string& command, const py::object& scene, const std::string& preset, const py::object& restart,
                       const py::object& out, int threads, const py::object& seed, const py::object& grains,
                       const py::object& checkpoint, std::int64_t every, double minutes, bool progress, bool noVibration) {
          run::RunRequest q;
          q.command = command;
          q.scene = pathOr(scene);
          q.preset = preset;
          q.restart = pathOr(restart);
          q.out = pathOr(out);
          q.defaultOut = command == "oedometer" ? "oedometer-out" : std::filesystem::path(q.scene).stem().string();
          q.threads = threads;
          q.overrides = overridesOf(seed, grains, noVibration);
          q.checkpoint = pathOr(checkpoint);
          q.checkpointEvery = every;
          q.checkpointMinutes = minutes;
          q.progress = progress ? (command == "oedometer" ? stderr : stdout) : nullptr;
          q.interrupt = &interruptFlag;
          run::RunOutcome r;
          {
            InterruptScope scope;
            py::gil_scoped_release release;
            r = run::execute(q);
          }
          if (r.summary.interrupted) {
            PyErr_SetString(PyExc_KeyboardInterrupt, ("interrupted at step " + std::to_string(r.summary.steps) +
                                                      "; checkpoint written to " + r.checkpoint).c_str());
            throw py::error_already_set();
          }
          py::dict d;
          d["out"] = r.summary.outDir;
          d["checkpoint"] = r.checkpoint;
          d["steps"] = r.summary.steps;
          d["time"] = r.summary.time;
          d["wall_seconds"] = r.summary.wallSeconds;
          return d;
        },
        py::arg("command"), py::arg("scene"), py::arg("preset"), py::arg("restart"), py::arg("out"), py::arg("threads"),
        py::arg("seed"), py::arg("grains"), py::arg("checkpoint"), py::arg("checkpoint_every"), py::arg("checkpoint_minutes"),
        py::arg("progress"), py::arg("no_vibration") = false, "run::execute, as the commands call it; see ballast.run_scene and ballast.oedometer");
}

}  // namespace ballast::python
