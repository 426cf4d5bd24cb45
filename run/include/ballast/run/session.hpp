// A run driven call by call: the one stage runner (runner.hpp runs a whole scene through it) opened on
// a scene or a checkpoint, advanced by steps or stages, with the simulation open to changes between
// calls (gravity, friction, wall motion: what a script's callback does). A stage that meets its stop
// ends and the next begins within the call that made the step, and the end of the last stage
// finishes the run (final state, report), so the outputs do not depend on how the steps were grouped
// into calls: stepping one step at a time writes the bytes of an uninterrupted `ballast run`.
#pragma once

#include "ballast/run/runner.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace ballast::run {

class Runner;

class Session {
 public:
  // A fresh run: builds the scene's simulation (threads > 0 overrides the scene's), makes `outDir`,
  // writes the log's head and begins the first stage. InputError for a scene that cannot be built,
  // OutputError when a file cannot be written.
  static std::unique_ptr<Session> start(Scene scene, const std::string& outDir, int threads, const RunControl& control);
  // The continuation of a checkpoint, at the step it was written (restartRun's rules).
  static std::unique_ptr<Session> restart(const std::string& checkpoint, const RestartOptions& options,
                                          const RunControl& control);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // Up to `n` steps; fewer when the run finishes, when RunControl::interrupt stops it (after its
  // checkpoint) or, with `inStage`, when the stage under way ends. Returns the steps made.
  std::int64_t step(std::int64_t n, bool inStage = false);
  // The stage under way to its stop (or to an interrupt); returns the steps made.
  std::int64_t runStage();
  // Every stage left.
  void run();

  bool finished() const;     // the last stage has ended and the outputs are written
  bool interrupted() const;  // stopped by RunControl::interrupt; the session takes no more steps
  int stage() const;         // the stage under way (the last one once finished)
  const Scene& scene() const;
  const std::string& outDir() const;
  solver::Simulation& simulation();
  const solver::Simulation& simulation() const;
  const std::vector<StageRecord>& stages() const;  // finished ones, restarts included
  const std::string& historyText() const;          // the CSV so far, as the file will hold it
  // Writes the history so far to its file (it is written after every stage anyway).
  void flushHistory();
  // A checkpoint of this step at `path`, as the runner writes one (`ballast run --restart` continues it).
  void writeCheckpoint(const std::string& path);
  // The run's summary; the simulation moves into it and the session is done with.
  RunSummary release();

 private:
  explicit Session(std::unique_ptr<Runner> runner);
  std::unique_ptr<Runner> runner_;
};

}  // namespace ballast::run
