#include "ballast/run/runner.hpp"

#include "ballast/run/session.hpp"

#include "ballast/base/files.hpp"
#include "ballast/io/yade_text.hpp"
#include "ballast/run/build.hpp"
#include "ballast/run/checkpoint.hpp"
#include "ballast/run/fragments.hpp"
#include "ballast/run/history.hpp"
#include "ballast/run/snapshot.hpp"
#include "ballast/solver/measures.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>

namespace ballast::run {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string format(const char* f, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, f, args...);
  return buf;
}

// Progress lines go to the control's stream and to the scene's log file in the run folder.
class Log {
 public:
  Log(std::FILE* progress, const std::string& path, bool append) : progress_(progress) {
    if (path.empty()) return;
    file_.open(path, append ? std::ios::app : std::ios::trunc);
    if (!file_) throw OutputError("cannot write " + path);
  }
  void line(const std::string& s) {
    if (progress_) std::fprintf(progress_, "%s\n", s.c_str()), std::fflush(progress_);
    if (file_.is_open()) file_ << s << '\n' << std::flush;
  }

 private:
  std::FILE* progress_;
  std::ofstream file_;
};

void saveStageTimes(ByteWriter& w, const solver::StageTimes& t) {
  for (double x : t.seconds) w.put(x);
}

solver::StageTimes restoreStageTimes(ByteReader& r) {
  solver::StageTimes t;
  for (double& x : t.seconds) x = r.get<double>("stage times");
  return t;
}

void saveOverrides(ByteWriter& w, const SceneOverrides& o) {
  w.putBool(o.seed.has_value());
  w.put<std::uint64_t>(o.seed.value_or(0));
  w.putBool(o.grains.has_value());
  w.put<std::int32_t>(o.grains.value_or(0));
  w.putBool(o.crushing);
  w.putBool(o.noVibration);
}

SceneOverrides restoreOverrides(ByteReader& r) {
  SceneOverrides o;
  const bool seed = r.getBool("overrides");
  const auto s = r.get<std::uint64_t>("overrides");
  const bool grains = r.getBool("overrides");
  const auto g = r.get<std::int32_t>("overrides");
  if (seed) o.seed = s;
  if (grains) {
    if (g < 1) r.fail("overrides", "grain count out of range");
    o.grains = g;
  }
  o.crushing = r.getBool("overrides");
  o.noVibration = r.getBool("overrides");
  return o;
}

// Where a scene came from, as the checkpoint keeps it: parsing it again gives the same scene.
struct SceneSource {
  std::string text, file, baseDir;
  SceneOverrides overrides;
};

// Whether the stop of a stage is met now, without a step: the tests of solver::Simulation::run, in its
// order, so that a stage paused right at its stop ends in the call that made its last step.
std::optional<solver::StopReason> stopMet(const solver::StopCondition& stop, const solver::Simulation& sim) {
  const std::int64_t done = sim.stepCount() - stop.originStep;
  if (stop.steps > 0 && done >= stop.steps) return solver::StopReason::Steps;
  if (stop.time > 0.0 && sim.time() - stop.originTime >= stop.time * (1.0 - 1e-12)) return solver::StopReason::Time;
  return solver::restReached(stop, sim, done);
}

}  // namespace

// The stage machine behind Session (and so behind runScene and restartRun): it owns the scene, the
// simulation, the log, the history and the snapshots; a stage begins as soon as the one before it ends.
class Runner {
 public:
  Runner(Scene scene, std::unique_ptr<solver::Simulation> sim, std::string outDir, const RunControl& control,
         std::unique_ptr<Log> log)
      : scene_(std::move(scene)), sim_(std::move(sim)), out_(std::move(outDir)), control_(control),
        report_(makeReport(scene_)), log_(std::move(log)) {}

  // A fresh run: the placement reports of the build.
  void start(std::vector<FillReport> fills) { fills_ = std::move(fills); }

  // A restarted run: the runner's state from a checkpoint.
  void resume(ByteReader& r, const std::string& overriddenBy) {
    stage_ = r.get<std::int32_t>("stage");
    if (stage_ < 0 || stage_ >= static_cast<int>(scene_.stages.size())) r.fail("stage", "not a stage of the scene");
    // The walls present must be those that entered up to the stage under way.
    int walls = 0;
    for (const SceneWall& w : scene_.walls) walls += w.enter <= stage_ ? 1 : 0;
    if (walls != sim_->wallCount()) r.fail("stage", "the walls of the checkpoint do not match the scene " + scene_.file);
    origin_.step = r.get<std::int64_t>("stage origin");
    origin_.time = r.get<double>("stage origin");
    historyText_ = r.getString("history");
    finished_.resize(r.getCount("finished stages", 80));
    if (static_cast<int>(finished_.size()) != stage_) r.fail("finished stages", "do not match the stage under way");
    for (StageRecord& s : finished_) {
      s.name = r.getString("stage record");
      s.simulatedTime = r.get<double>("stage record"), s.wallSeconds = r.get<double>("stage record");
      s.steps = r.get<std::int64_t>("stage record");
      s.grains = r.get<std::int32_t>("stage record"), s.removed = r.get<std::int32_t>("stage record");
      s.reason = r.getEnum<solver::StopReason>("stage record", solver::kLastStopReason);
      s.times = restoreStageTimes(r);
    }
    stageWallBefore_ = r.get<double>("stage wall time");
    stageTimesBefore_ = restoreStageTimes(r);
    stageRemoved_ = r.get<std::int32_t>("stage removals");
    nextSnapshotTime_ = r.get<std::int32_t>("stage snapshots");
    snapshotTimes_ = r.getVector<double>("snapshot times");
    if (r.getBool("wall drawing")) {
      WallDrawing d;
      for (double* x : {&d.planeHalfSize, &d.planeThickness, &d.cylinderBottom, &d.cylinderTop}) *x = r.get<double>("wall drawing");
      d.cylinderSegments = r.get<std::int32_t>("wall drawing");
      if (d.cylinderSegments < 3 || d.cylinderSegments > 100000) r.fail("wall drawing", "bad segment count");
      drawing_ = d;
    }
    wallBefore_ = r.get<double>("wall time");
    fills_.resize(r.getCount("fills", 16));
    for (FillReport& f : fills_) {
      f.placed = r.get<std::int32_t>("fill"), f.trials = r.get<std::int32_t>("fill");
      f.seconds = r.get<double>("fill");
    }
    overriddenBy_ = r.getString("scene replaced by");
    replacedNow_ = !overriddenBy.empty();
    if (replacedNow_) overriddenBy_ = overriddenBy;
    if (r.getBool("report") != (report_ != nullptr)) r.fail("report", "the scene's report does not match the checkpoint's");
    if (report_) report_->restoreState(r);
    if (!r.atEnd()) r.fail("end", "unexpected bytes after the runner state");
    resuming_ = true;
    restarted_ = true;
  }

  // Opens the history and the snapshots; a fresh run then begins its first stage (a resumed stage made
  // its changes before the checkpoint, and its counts run from where it began).
  void open() {
    started_ = Clock::now();
    lastCheckpoint_ = started_;
    lastReport_ = started_;
    if (resuming_) history_.emplace(scene_.output.columns, std::move(historyText_));
    else history_.emplace(scene_.output.columns);
    series_.emplace(out_, scene_.output.vtuPrefix);
    if (control_.distribution) series_->setPiece(control_.distribution->part(), control_.distribution->parts());
    if (resuming_) {
      series_->resume(snapshotTimes_, drawing_);
      log_->line(format("resumed at step %lld, t = %.6g s, in stage %d '%s' (%d thread(s))",
                        static_cast<long long>(sim_->stepCount()), sim_->time(), stage_, scene_.stages[stage_].name.c_str(),
                        sim_->options().threads));
      if (replacedNow_)
        log_->line("scene from here on replaced by " + overriddenBy_ + " (the run now differs from an uninterrupted one)");
    } else {
      if (scene_.output.vtuEvery > 0) snapshot();  // the start, before the first stage's changes
      beginStage(stage_);
    }
  }

  // Up to `maxSteps` steps of the stage under way. When the stage meets its stop it ends and the next
  // one begins; the end of the last finishes the run. Returns the steps made.
  std::int64_t advance(std::int64_t maxSteps) {
    if (finished_run_ || interrupted_) return 0;
    const std::int64_t s0 = sim_->stepCount();
    bool paused = false;
    solver::StopReason reason = runStage(stage_, maxSteps, paused);
    if (reason == solver::StopReason::Observer && !paused) {
      interrupted_ = true;
      flushHistory();
      log_->line(format("interrupted at step %lld, t = %.6g s%s", static_cast<long long>(sim_->stepCount()), sim_->time(),
                        control_.checkpoint.empty() ? "" : "; checkpoint written"));
      return sim_->stepCount() - s0;
    }
    if (paused) {
      const auto met = stopMet(stageStop(stage_), *sim_);
      if (!met) return sim_->stepCount() - s0;
      reason = *met;
    }
    endStage(stage_, reason);
    if (stage_ + 1 < static_cast<int>(scene_.stages.size())) {
      beginStage(++stage_);
    } else {
      finish();
      finished_run_ = true;
    }
    return sim_->stepCount() - s0;
  }

  bool finished() const { return finished_run_; }
  bool interrupted() const { return interrupted_; }
  int stage() const { return stage_; }
  const Scene& scene() const { return scene_; }
  const std::string& outDir() const { return out_; }
  solver::Simulation& simulation() { return *sim_; }
  const std::vector<StageRecord>& stages() const { return finished_; }
  const std::string& historyText() const { return history_->text(); }

  void flushHistory() {
    if (control_.writes && !scene_.output.history.empty()) history_->write(out_ + "/" + scene_.output.history);
  }

  // A checkpoint of the state between two steps.
  void writeCheckpointNow(const std::string& path) { checkpoint(path, stageWallBefore_, stageTimesBefore_, history_->text()); }

  RunSummary release() {
    RunSummary summary;
    summary.outDir = out_;
    summary.steps = sim_->stepCount();
    summary.time = sim_->time();
    summary.stages = finished_;
    summary.interrupted = interrupted_;
    summary.checkpoints = checkpoints_;
    summary.wallSeconds = secondsSince(started_);
    summary.sim = std::move(sim_);
    return summary;
  }

 private:
  struct Origin {
    std::int64_t step = 0;
    double time = 0.0;
  };

  RunView view() const {
    return {scene_, *sim_, out_, stage_, origin_.time, finished_, fills_, wallBefore_ + secondsSince(started_), restarted_,
            overriddenBy_, logFn_};
  }

  // A history row; columns of single grains need them current here (a run over processes holds a part).
  void record(int k) {
    if (history_->readsGrains()) sim_->synchronize();
    history_->record(*sim_, k);
  }

  void snapshot() {
    // Stage and periodic snapshots may fall on the same step: one file each time.
    if (!series_->times().empty() && series_->times().back() == sim_->time()) return;
    sim_->synchronize();  // the walls are drawn to all the grains; pieces are of the grains' owners
    series_->write(*sim_, [this] { sim_->synchronize(); });  // every process's pieces are written
  }

  void beginStage(int k) {
    const SceneStage& st = scene_.stages[k];
    solver::Simulation& sim = *sim_;
    origin_ = {sim.stepCount(), sim.time()};
    stageWallBefore_ = 0.0;
    stageTimesBefore_ = {};
    nextSnapshotTime_ = 0;
    stageRemoved_ = st.removeAbove ? sim.removeGrainsAbove(*st.removeAbove) : 0;
    std::vector<int> entered;  // walls of stage 0 are there from the build
    for (int w = 0; w < static_cast<int>(scene_.walls.size()); ++w)
      if (k > 0 && scene_.walls[w].enter == k) enterWall(scene_, w, origin_.time, sim), entered.push_back(w);
    if (st.gravity) sim.setGravity(*st.gravity);
    if (st.damping) sim.setDamping(*st.damping);
    if (st.dt) sim.setTimeStep(*st.dt);
    for (const auto& [mat, phi] : st.friction) {
      solver::Material m = sim.state().materials[mat];
      m.friction = phi;
      sim.setMaterial(mat, m);
    }
    for (const SceneStage::WallChange& c : st.walls) {
      solver::WallSpec& w = sim.wallSpec(c.wall);
      if (c.motion) w.motion = *c.motion;
      if (c.force) w.force = startingAt(*c.force, origin_.time);
      if (c.velocity) w.velocity = startingAt(*c.velocity, origin_.time);
      if (c.vibration) w.vibration = startingAt(c.vibration->u, origin_.time), w.vibrationDirection = c.vibration->direction;
    }
    if (k == 0) {
      const auto est = sim.estimateTimeStep();
      if (!(sim.dt() > 0.0)) {
        if (!(est.dt > 0.0)) throw InputError(scene_.file, 0, "no time step given and none can be estimated (no grains)");
        sim.setTimeStep(est.dt);
        log_->line(format("time step estimated: %.3g s (%.3g x critical %.3g s of grain %d: k = %.3g N/m, m = %.3g kg)",
                          est.dt, scene_.options.dtSafety, est.critical, est.grain, est.stiffness, est.mass));
      } else {
        log_->line(format("time step %.3g s (estimate %.3g s, critical %.3g s)", sim.dt(), est.dt, est.critical));
      }
    }
    std::string line = format("stage %d '%s': %d grains", k, st.name.c_str(), solver::aliveGrains(sim));
    if (st.removeAbove) line += format(", %d removed above z = %g", stageRemoved_, *st.removeAbove);
    for (int w : entered) {
      const Vec3& p = sim.wall(w).spec.wall.point;
      line += format(", wall '%s' enters at (%.6g, %.6g, %.6g) m", scene_.walls[w].spec.name.c_str(), p.x(), p.y(), p.z());
    }
    log_->line(line);
    if (k == 0 && sim.stepCount() == 0) record(k);
    if (report_) report_->stageStarted(view());
    if (st.snapshotStart) snapshot();
  }

  // The stop of stage k, its counts from where it began.
  solver::StopCondition stageStop(int k) const {
    const SceneStage& st = scene_.stages[k];
    solver::StopCondition stop = st.stop;
    stop.originStep = origin_.step;
    stop.originTime = origin_.time;
    if (st.minTime) stop.minSteps = static_cast<std::int64_t>(*st.minTime / sim_->dt());
    return stop;
  }

  // Runs stage k to its stop, an interrupt, or `maxSteps` steps (then `paused`, reason Observer).
  solver::StopReason runStage(int k, std::int64_t maxSteps, bool& paused) {
    const SceneStage& st = scene_.stages[k];
    const solver::StopCondition stop = stageStop(k);
    const int every = scene_.output.every;
    const solver::StageTimes times0 = sim_->totalTimes();
    const auto w0 = Clock::now();
    const std::int64_t s0 = sim_->stepCount();
    const solver::StopReason reason = sim_->run(stop, [&](const solver::Simulation& s) {
      if (s.stepCount() % every == 0) record(k);
      if (report_) report_->afterStep(view());
      const double t = s.time() - origin_.time;
      bool shot = scene_.output.vtuEvery > 0 && s.stepCount() % scene_.output.vtuEvery == 0;
      shot = shot || (st.snapshotEvery > 0 && s.stepCount() % st.snapshotEvery == 0);
      while (nextSnapshotTime_ < static_cast<int>(st.snapshotTimes.size()) && t >= st.snapshotTimes[nextSnapshotTime_]) {
        shot = true;
        ++nextSnapshotTime_;
      }
      if (shot) snapshot();
      if (secondsSince(lastReport_) > 2.0) {
        lastReport_ = Clock::now();
        const double rate = static_cast<double>(s.stepCount() - s0) / secondsSince(w0);
        std::string line = format("%s: t = %.4f s, %.0f steps/s, unbalanced %.3g, kinetic energy %.3g J, energy balance %.3g J",
                                  st.name.c_str(), t, rate, s.measures().unbalanced, s.energy().kinetic, s.energy().balance());
        if (stop.time > 0) line += format(", ETA <= %.0f s", (stop.time - t) / s.dt() / rate);
        log_->line(line);
      }
      // Of a run over processes, all stop at the step where any was interrupted.
      const bool interrupted = control_.distribution ? control_.distribution->interrupted()
                                                     : control_.interrupt && *control_.interrupt != 0;
      // A checkpoint due by this process's clock; of a run over processes, all write it when any asked.
      bool timed = control_.checkpointMinutes > 0.0 && secondsSince(lastCheckpoint_) >= 60.0 * control_.checkpointMinutes;
      if (control_.distribution) {
        control_.distribution->requestCheckpoint(timed);
        timed = control_.distribution->checkpointRequested();
      }
      if (!control_.checkpoint.empty() &&
          (interrupted || (control_.checkpointEvery > 0 && s.stepCount() % control_.checkpointEvery == 0) || timed)) {
        checkpoint(control_.checkpoint, stageWallBefore_ + secondsSince(w0), stageTimesBefore_ + (s.totalTimes() - times0),
                   history_->text());
        ++checkpoints_;
        if (control_.distribution) control_.distribution->requestCheckpoint(false);  // this one is written
      }
      if (interrupted) return false;
      paused = s.stepCount() - s0 >= maxSteps;
      return !paused;
    });
    // A stage run in several calls adds up its wall time and stage times.
    stageWall_ = stageWallBefore_ + secondsSince(w0);
    stageTimes_ = stageTimesBefore_ + (sim_->totalTimes() - times0);
    stageWallBefore_ = stageWall_;
    stageTimesBefore_ = stageTimes_;
    return reason;
  }

  void endStage(int k, solver::StopReason reason) {
    const SceneStage& st = scene_.stages[k];
    solver::Simulation& sim = *sim_;
    if (sim.stepCount() % scene_.output.every != 0) record(k);
    StageRecord rec;
    rec.name = st.name;
    rec.simulatedTime = sim.time() - origin_.time;
    rec.steps = sim.stepCount() - origin_.step;
    rec.wallSeconds = stageWall_;
    rec.grains = sim.measures().grains;
    rec.removed = stageRemoved_;
    rec.reason = reason;
    rec.times = stageTimes_;
    finished_.push_back(rec);
    flushHistory();
    const solver::Energies& e = sim.energy();
    log_->line(format("  stopped by %s at step %lld, t = %.6g s; unbalanced %.3g; %d contacts, %d wall contacts",
                      solver::stopReasonName(reason), static_cast<long long>(sim.stepCount()), sim.time(),
                      sim.measures().unbalanced, sim.measures().contacts, sim.measures().wallContacts));
    // The crushing term is named only when a scene crushes, so that other runs' logs read as before.
    const bool crushes = sim.state().crushing.criterion != solver::CrushingOptions::Criterion::None || e.crushing != 0.0;
    // Likewise the work of shear stiffness changes, for the area shear model.
    const bool stiffening = sim.options().shearModel != solver::ShearModel::Paper || e.stiffnessWork != 0.0;
    log_->line(format("  energy: kinetic %.4g, elastic %.4g + %.4g, friction %.4g, damping %.4g, removed %.4g%s, "
                      "left by separated contacts %.4g; gravity work %.4g, load work %.4g%s, initial %.4g; balance %.3g (%.2g %% of %.4g)",
                      e.kinetic, e.elasticNormal, e.elasticShear, e.friction, e.damping, e.removed,
                      crushes ? format(", crushing %.4g", e.crushing).c_str() : "", e.separated, e.gravityWork, e.loadWork,
                      stiffening ? format(", shear stiffness changes %.4g", e.stiffnessWork).c_str() : "", e.initial, e.balance(), e.scale() > 0 ? 100.0 * std::abs(e.balance()) / e.scale() : 0.0, e.scale()));
    log_->line(format("  normal law on contacts capped by one face: integrated work %.4g J, Winkler potential %.4g J "
                      "(the law's unreturned work there: %.3g J)",
                      e.cappedNormal, e.winkler, e.cappedNormal - e.winkler));
    const double ms = rec.steps > 0 ? 1e3 / static_cast<double>(rec.steps) : 0.0;
    std::string split = format("  %s: %.4g s simulated in %lld steps, %.1f s wall, %.3f ms/step:", st.name.c_str(), rec.simulatedTime,
                               static_cast<long long>(rec.steps), rec.wallSeconds, ms * rec.wallSeconds);
    for (size_t s = 0; s < solver::kStageCount; ++s)
      split += format(" %s %.3f,", solver::stageName(static_cast<solver::Stage>(s)), ms * rec.times.seconds[s]);
    split += format(" recording and output %.3f", ms * (rec.wallSeconds - rec.times.total()));
    log_->line(split);
    sim.synchronize();  // the report may read every grain
    if (report_) report_->stageEnded(view());
    if (st.snapshotEnd) snapshot();
  }

  void finish() {
    solver::Simulation& sim = *sim_;
    if (scene_.output.vtuEvery > 0 && sim.stepCount() % scene_.output.vtuEvery != 0) snapshot();
    sim.synchronize();
    if (control_.writes && !scene_.output.final.empty()) {
      std::vector<io::YadePolyhedron> polys;
      const solver::Bodies& b = sim.bodies();
      for (int i = 0; i < b.size(); ++i)
        if (b.alive[i]) polys.push_back(io::fromPosed(i, sim.shapes()[b.shape[i]], b.pose[i]));
      io::writeYadeText(out_ + "/" + scene_.output.final, polys);
    }
    if (control_.writes && !scene_.output.fragments.empty()) writeGrainLibrary(out_ + "/" + scene_.output.fragments, sim, scene_);
    if (report_ && control_.writes) report_->finish(view());
    const double wall = wallBefore_ + secondsSince(started_);
    const solver::StageTimes& t = sim.totalTimes();
    const double n = sim.stepCount() > 0 ? static_cast<double>(sim.stepCount()) : 1.0;
    std::string line = format("done: %lld steps in %.3g s (this process: %.3g ms/step:", static_cast<long long>(sim.stepCount()), wall,
                              1e3 * secondsSince(started_) / n);
    for (size_t s = 0; s < solver::kStageCount; ++s)
      line += format("%s %s %.3g", s ? "," : "", solver::stageName(static_cast<solver::Stage>(s)), 1e3 * t.seconds[s] / n);
    log_->line(line + ")");
  }

  void checkpoint(const std::string& path, double stageWall, const solver::StageTimes& stageTimes, const std::string& history) {
    ByteWriter w;
    w.putString(scene_.text);
    w.putString(scene_.file);
    w.putString(scene_.baseDir);
    saveOverrides(w, scene_.overrides);
    w.putString(out_);
    w.put<std::int32_t>(stage_);
    w.put(origin_.step);
    w.put(origin_.time);
    w.putString(history);
    w.put<std::uint64_t>(finished_.size());
    for (const StageRecord& s : finished_) {
      w.putString(s.name);
      w.put(s.simulatedTime), w.put(s.wallSeconds), w.put(s.steps);
      w.put<std::int32_t>(s.grains), w.put<std::int32_t>(s.removed);
      w.put(static_cast<std::uint8_t>(s.reason));
      saveStageTimes(w, s.times);
    }
    w.put(stageWall);
    saveStageTimes(w, stageTimes);
    w.put<std::int32_t>(stageRemoved_);
    w.put<std::int32_t>(nextSnapshotTime_);
    w.putVector(series_->times());
    const auto& d = series_->drawing();
    w.putBool(d.has_value());
    if (d) {
      for (double x : {d->planeHalfSize, d->planeThickness, d->cylinderBottom, d->cylinderTop}) w.put(x);
      w.put<std::int32_t>(d->cylinderSegments);
    }
    w.put(wallBefore_ + secondsSince(started_));
    w.put<std::uint64_t>(fills_.size());
    for (const FillReport& f : fills_) w.put<std::int32_t>(f.placed), w.put<std::int32_t>(f.trials), w.put(f.seconds);
    w.putString(overriddenBy_);
    w.putBool(report_ != nullptr);
    if (report_) report_->saveState(w);
    writeCheckpoint(path, control_.command, *sim_, w, control_.writes);
    lastCheckpoint_ = Clock::now();
  }

  Scene scene_;
  std::unique_ptr<solver::Simulation> sim_;
  std::string out_;
  RunControl control_;
  std::unique_ptr<Report> report_;
  std::unique_ptr<Log> log_;
  std::function<void(const std::string&)> logFn_ = [this](const std::string& s) { log_->line(s); };
  std::optional<History> history_;
  std::optional<SnapshotSeries> series_;
  std::vector<FillReport> fills_;
  std::vector<StageRecord> finished_;
  int stage_ = 0;
  Origin origin_;
  std::string historyText_;
  double stageWallBefore_ = 0.0, stageWall_ = 0.0;
  solver::StageTimes stageTimesBefore_, stageTimes_;
  int stageRemoved_ = 0, nextSnapshotTime_ = 0;
  std::vector<double> snapshotTimes_;
  std::optional<WallDrawing> drawing_;
  double wallBefore_ = 0.0;
  std::string overriddenBy_;
  bool resuming_ = false, restarted_ = false, replacedNow_ = false;  // replaced: by this restart
  bool finished_run_ = false, interrupted_ = false;
  int checkpoints_ = 0;  // written by this process
  Clock::time_point started_ = Clock::now(), lastCheckpoint_ = Clock::now(), lastReport_ = Clock::now();
};

namespace {

void prepareFolder(const std::string& out, const Scene& scene) {
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw OutputError("cannot create " + out + ": " + ec.message());
  // The run folder documents itself: the scene as given (command-line changes are in the log).
  const std::string copy = out + "/scene.toml";
  if (std::filesystem::path(copy).lexically_normal() != std::filesystem::path(scene.file).lexically_normal())
    writeFileAtomically(copy, [&](std::ostream& o) { o << scene.text; });
}

std::string overridesText(const SceneOverrides& o) {
  std::string s;
  if (o.seed) s += format(" --seed %llu", static_cast<unsigned long long>(*o.seed));
  if (o.grains) s += format(" --grains %d", *o.grains);
  if (o.crushing) s += " --crushing";
  return s;
}

}  // namespace

std::unique_ptr<Session> Session::start(Scene scene, const std::string& outDir, int threads, const RunControl& control) {
  // Everything that can be refused is checked before the folder is made.
  const auto t0 = Clock::now();
  BuiltScene built = buildSimulationTakingShapes(scene, threads);  // the run reads the simulation's shapes
  built.sim->setDistribution(control.distribution);
  const double buildSeconds = secondsSince(t0);
  if (control.writes) prepareFolder(outDir, scene);
  auto log = std::make_unique<Log>(control.progress, scene.output.log.empty() || !control.writes ? "" : outDir + "/" + scene.output.log, false);
  log->line(format("ballast %s: scene %s%s: %d grains, %zu shapes, %d walls, %zu stages, %d thread(s); output in %s",
                   control.command.c_str(), scene.file.c_str(), overridesText(scene.overrides).c_str(), built.sim->bodies().size(),
                   built.sim->shapes().size(), built.sim->wallCount(), scene.stages.size(), built.sim->options().threads,
                   outDir.c_str()));
  for (size_t i = 0; i < built.fills.size(); ++i)
    log->line(format("placement: %d grains in %d trials (%.2f s), seed %llu", built.fills[i].placed, built.fills[i].trials,
                     built.fills[i].seconds, static_cast<unsigned long long>(scene.fills[i].seed)));
  log->line(format("built in %.2f s", buildSeconds));
  auto runner = std::make_unique<Runner>(std::move(scene), std::move(built.sim), outDir, control, std::move(log));
  runner->start(std::move(built.fills));
  runner->open();
  return std::unique_ptr<Session>(new Session(std::move(runner)));
}

std::unique_ptr<Session> Session::restart(const std::string& path, const RestartOptions& options, const RunControl& control) {
  Checkpoint c = readCheckpoint(path, options.threads);
  ByteReader& r = c.runnerState;
  SceneSource source;
  source.text = r.getString("scene text");
  source.file = r.getString("scene file");
  source.baseDir = r.getString("scene folder");
  source.overrides = restoreOverrides(r);
  const std::string originalOut = r.getString("output folder");
  Scene scene = parseScene(source.text, source.file, source.baseDir, source.overrides);
  std::string replacedBy;
  if (options.scene) {
    // The replacement must describe the same run: the same stages and walls, in the same order.
    const Scene& s = *options.scene;
    auto refuse = [&](const std::string& why) { throw InputError(s.file, 0, "cannot replace the scene of " + path + ": " + why); };
    if (s.stages.size() != scene.stages.size()) refuse("it has " + std::to_string(s.stages.size()) + " stages, the run " + std::to_string(scene.stages.size()));
    for (size_t k = 0; k < s.stages.size(); ++k)
      if (s.stages[k].name != scene.stages[k].name) refuse("stage " + std::to_string(k) + " is '" + s.stages[k].name + "', not '" + scene.stages[k].name + "'");
    if (s.walls.size() != scene.walls.size()) refuse("its walls differ");
    for (size_t w = 0; w < s.walls.size(); ++w)
      if (s.walls[w].spec.name != scene.walls[w].spec.name || s.walls[w].enter != scene.walls[w].enter) refuse("its walls differ");
    if (s.report.kind != scene.report.kind) refuse("its report differs");
    replacedBy = s.file;
    // With the run's command-line changes, as the checkpoints from here on will parse it again.
    scene = parseScene(s.text, s.file, s.baseDir, source.overrides);
  }
  const std::string out = options.outDir.empty() ? originalOut : options.outDir;
  if (control.writes) {
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec) throw OutputError("cannot create " + out + ": " + ec.message());
  }
  c.sim->setDistribution(control.distribution);
  auto log = std::make_unique<Log>(control.progress, scene.output.log.empty() || !control.writes ? "" : out + "/" + scene.output.log, true);
  log->line(format("ballast %s --restart %s: scene %s%s, written by 'ballast %s'", control.command.c_str(), path.c_str(),
                   source.file.c_str(), overridesText(source.overrides).c_str(), c.command.c_str()));
  auto runner = std::make_unique<Runner>(std::move(scene), std::move(c.sim), out, control, std::move(log));
  runner->resume(r, replacedBy);
  runner->open();
  return std::unique_ptr<Session>(new Session(std::move(runner)));
}

Session::Session(std::unique_ptr<Runner> runner) : runner_(std::move(runner)) {}
Session::~Session() = default;

std::int64_t Session::step(std::int64_t n, bool inStage) {
  const int k = runner_->stage();
  std::int64_t done = 0;
  while (done < n && !finished() && !interrupted() && !(inStage && runner_->stage() != k)) done += runner_->advance(n - done);
  return done;
}

std::int64_t Session::runStage() { return step(std::numeric_limits<std::int64_t>::max(), true); }

void Session::run() {
  while (!finished() && !interrupted()) runner_->advance(std::numeric_limits<std::int64_t>::max());
}

bool Session::finished() const { return runner_->finished(); }
bool Session::interrupted() const { return runner_->interrupted(); }
int Session::stage() const { return runner_->stage(); }
const Scene& Session::scene() const { return runner_->scene(); }
const std::string& Session::outDir() const { return runner_->outDir(); }
solver::Simulation& Session::simulation() { return runner_->simulation(); }
const solver::Simulation& Session::simulation() const { return runner_->simulation(); }
const std::vector<StageRecord>& Session::stages() const { return runner_->stages(); }
const std::string& Session::historyText() const { return runner_->historyText(); }
void Session::flushHistory() { runner_->flushHistory(); }
void Session::writeCheckpoint(const std::string& path) { runner_->writeCheckpointNow(path); }
RunSummary Session::release() { return runner_->release(); }

RunSummary runScene(const Scene& scene, const std::string& outDir, int threads, const RunControl& control) {
  std::unique_ptr<Session> s = Session::start(scene, outDir, threads, control);
  s->run();
  return s->release();
}

RunSummary restartRun(const std::string& path, const RestartOptions& options, const RunControl& control) {
  std::unique_ptr<Session> s = Session::restart(path, options, control);
  s->run();
  return s->release();
}

}  // namespace ballast::run
