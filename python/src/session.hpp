// The Python face of run::Session: the session, the script's callbacks, and a guard against a second
// thread touching the state while a step loop (which runs without the GIL) changes it.
#pragma once

#include "ballast/run/session.hpp"

#include <pybind11/pybind11.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace ballast::python {

struct Callback {
  pybind11::object fn;
  std::int64_t every = 1;
  int id = 0;
};

class PySession {
 public:
  PySession(std::unique_ptr<run::Session> s, std::string checkpoint) : session_(std::move(s)), checkpoint_(std::move(checkpoint)) {}

  // The session, when no step loop is running (RuntimeError otherwise).
  run::Session& session();
  solver::Simulation& sim() { return session().simulation(); }
  const std::string& checkpointPath() const { return checkpoint_; }

  std::vector<Callback> callbacks;
  int nextCallback = 1;
  bool busy = false;  // a step loop runs (without the GIL)

 private:
  std::unique_ptr<run::Session> session_;
  std::string checkpoint_;  // where Ctrl-C's checkpoint goes ("" : none)
};

// The state of the simulation as numpy arrays and dicts (session_state.cpp).
void bindSessionState(pybind11::module_& m, pybind11::class_<PySession>& c);

}  // namespace ballast::python
