#include "ballast/run/oedometer.hpp"

#include "ballast/base/files.hpp"
#include "ballast/solver/measures.hpp"
#include "ballast/plot/format.hpp"
#include "ballast/plot/oedometer_figures.hpp"
#include "ballast/plot/render.hpp"
#include "ballast/run/grading.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numbers>

namespace ballast::run {

LoadCurveAnalysis analyseLoadCurve(const LoadCurve& c, double peakForce) {
  LoadCurveAnalysis a;
  for (double u : c.u) a.peakDisplacement = std::min(a.peakDisplacement, u);
  a.residualDisplacement = c.u.empty() ? 0.0 : c.u.back();
  constexpr double kSettlementForce = 1e5;
  for (size_t i = 0; i < c.F.size(); ++i) {
    if (-c.F[i] < kSettlementForce) continue;
    double u = c.u[i];
    if (i > 0 && -c.F[i - 1] < kSettlementForce) {
      const double w = (kSettlementForce + c.F[i - 1]) / (c.F[i - 1] - c.F[i]);
      u = c.u[i - 1] + w * (c.u[i] - c.u[i - 1]);
    }
    a.settlementAt100kN = -u;
    break;
  }
  size_t peak = 0;
  for (size_t i = 0; i < c.F.size(); ++i)
    if (c.F[i] < c.F[peak]) peak = i;
  double su = 0, sf = 0, suu = 0, suf = 0;
  int n = 0;
  for (size_t i = peak; i < c.F.size(); ++i) {
    if (-c.F[i] < 0.5 * peakForce) break;
    su += c.u[i], sf += c.F[i], suu += c.u[i] * c.u[i], suf += c.u[i] * c.F[i], ++n;
  }
  const double den = n * suu - su * su;
  a.unloadingStiffness = n >= 2 && den > 0 ? (n * suf - su * sf) / den : 0.0;
  return a;
}

double topOfGrains(const solver::Simulation& sim) {
  double top = -std::numeric_limits<double>::infinity();
  const solver::Bodies& b = sim.bodies();
  for (int id = 0; id < b.size(); ++id) {
    if (!b.alive[id]) continue;
    for (const Vec3& v : sim.shapes()[b.shape[id]].vertices) top = std::max(top, b.pose[id].apply(v).z());
  }
  return top;
}

double porosity(const solver::Simulation& sim, double radius, double bottom, double top) {
  return 1.0 - solver::grainVolume(sim) / (std::numbers::pi * radius * radius * (top - bottom));
}

namespace {

class OedometerReport : public Report {
 public:
  explicit OedometerReport(const SceneReport& r) : r_(r) {}

  void stageStarted(const RunView& v) override {
    if (v.stage != r_.stage) return;
    loadStart_ = v.sim.time();
    plateStart_ = plate(v).spec.wall.point.z();
    h0_ = plateStart_ - v.sim.wall(r_.container).spec.wall.point.z();  // the specimen's height: plate over the floor
    kept_ = solver::aliveGrains(v.sim);
    const double duration = v.scene.stages[r_.stage].stop.time;
    every_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::llround(duration / v.sim.dt() / r_.points)));
    if (crushing(v)) passingBefore_ = percentPassing(grainSizes(v.sim), sieveApertures());
  }

  void afterStep(const RunView& v) override {
    if (v.stage != r_.stage || v.sim.stepCount() % every_ != 0) return;
    const solver::WallBody& p = plate(v);
    curve_.t.push_back(v.sim.time() - loadStart_);
    curve_.F.push_back(-p.appliedForce);  // the paper's sign: compression negative
    curve_.u.push_back(p.spec.wall.point.z() - plateStart_);
    curve_.reaction.push_back(p.contactForce.z());
    // The share of contacts at the Coulomb cap, at the sample of the largest load so far.
    const solver::Measures& m = v.sim.measures();
    if (curve_.F.back() <= peakF_) {
      peakF_ = curve_.F.back();
      const int all = m.contacts + m.wallContacts;
      slidingAtPeak_ = all > 0 ? static_cast<double>(m.slidingContacts) / all : 0.0;
    }
    if (crushing(v)) {
      splits_.push_back(static_cast<double>(v.sim.state().splits));
      fines_.push_back(v.sim.state().finesMass);
    }
  }

  void stageEnded(const RunView& v) override {
    // Porosity inside the container up to the plate, or up to the highest vertex before the plate is on.
    const contact::Wall& c = v.sim.wall(r_.container).spec.wall;
    const bool plateOn = r_.plate < v.sim.wallCount();
    const double top = plateOn ? plate(v).spec.wall.point.z() : topOfGrains(v.sim);
    porosity_.push_back(porosity(v.sim, c.radius, c.point.z(), top));
    v.log(v.stages.back().name + ": porosity " + std::to_string(porosity_.back()) + (plateOn ? " (up to the plate)" : " (up to the top grain)"));
  }

  void finish(const RunView& v) override {  // not const: a missing grading before loading is filled in
    double largest = 0.0;
    for (double f : curve_.F) largest = std::max(largest, -f);
    const LoadCurveAnalysis a = analyseLoadCurve(curve_, r_.peakForce.value_or(largest));
    const std::string& out = v.outDir;
    const double area = std::numbers::pi * r_.specimenRadius * r_.specimenRadius;
    const double h = r_.specimenHeight, h0 = h0_;
    writeFileAtomically(out + "/load_displacement.csv", [&](std::ostream& o) {
      o << std::setprecision(10) << "t,F,u,plate_reaction\n";
      for (size_t i = 0; i < curve_.t.size(); ++i)
        o << curve_.t[i] << ',' << curve_.F[i] << ',' << curve_.u[i] << ',' << curve_.reaction[i] << '\n';
    });
    writeFileAtomically(out + "/stress_volume.csv", [&](std::ostream& o) {
      // The model's own V/V0 over its height at the start of loading, and the paper's over 150 mm.
      o << std::setprecision(10) << "t,sigma,V_over_V0,V_over_V0_paper\n";
      for (size_t i = 0; i < curve_.t.size(); ++i)
        o << curve_.t[i] << ',' << -curve_.F[i] / area << ',' << (h0 + curve_.u[i]) / h0 << ',' << (h + curve_.u[i]) / h << '\n';
    });
    std::vector<double> passingAfter;
    if (crushing(v)) {
      // Crushing switched on by a replacement scene after the loading began has no samples before it.
      const double nan = std::numeric_limits<double>::quiet_NaN();
      const size_t missing = curve_.t.size() - std::min(curve_.t.size(), splits_.size());
      writeFileAtomically(out + "/crushing.csv", [&](std::ostream& o) {
        o << std::setprecision(10) << "t,F,splits,fines_mass\n";
        for (size_t i = 0; i < curve_.t.size(); ++i)
          o << curve_.t[i] << ',' << curve_.F[i] << ',' << (i < missing ? nan : splits_[i - missing]) << ','
            << (i < missing ? nan : fines_[i - missing]) << '\n';
      });
      passingAfter = percentPassing(grainSizes(v.sim), sieveApertures());
      if (passingBefore_.size() != passingAfter.size()) passingBefore_.assign(passingAfter.size(), nan);
      writeFileAtomically(out + "/grading.csv", [&](std::ostream& o) {
        o << std::setprecision(10) << "sieve_mm,passing_before,passing_after\n";
        for (size_t i = 0; i < sieveApertures().size(); ++i)
          o << 1e3 * sieveApertures()[i] << ',' << passingBefore_[i] << ',' << passingAfter[i] << '\n';
      });
    }
    writeSummary(v, a);
    if (!r_.figures.empty()) {
      try {
        std::string formats;
        for (const std::string& f : r_.figures) formats += (formats.empty() ? "" : ",") + f;
        auto files = plot::writeOedometerFigures({out}, out, plot::parseFormats(formats));
        if (crushing(v)) {
          const auto grading = plot::writeChart(gradingChart(passingAfter), out + "/fig_grading", plot::parseFormats(formats));
          files.insert(files.end(), grading.begin(), grading.end());
        }
        std::string list;
        for (const std::string& f : files) list += (list.empty() ? "" : ", ") + f;
        v.log("figures: " + list);
      } catch (const std::exception& e) {
        // The data files are written; a figure that cannot be drawn is no reason to call the run failed.
        v.log(std::string("warning: no figures: ") + e.what());
      }
    }
    char buf[256];
    std::snprintf(buf, sizeof buf, "done: peak u %.4g m, residual u %.4g m, unloading stiffness %.4g N/m, %lld steps, %.1f s wall",
                  a.peakDisplacement, a.residualDisplacement, a.unloadingStiffness, static_cast<long long>(v.sim.stepCount()),
                  v.wallSeconds);
    v.log(buf);
  }

  void saveState(ByteWriter& w) const override {
    w.put(loadStart_), w.put(plateStart_), w.put(h0_), w.put(peakF_), w.put(slidingAtPeak_), w.put(every_);
    w.put<std::int32_t>(kept_);
    w.putVector(curve_.t), w.putVector(curve_.F), w.putVector(curve_.u), w.putVector(curve_.reaction);
    w.putVector(porosity_);
    w.putVector(splits_), w.putVector(fines_), w.putVector(passingBefore_);
  }

  void restoreState(ByteReader& r) override {
    loadStart_ = r.get<double>("report"), plateStart_ = r.get<double>("report"), h0_ = r.get<double>("report");
    peakF_ = r.get<double>("report"), slidingAtPeak_ = r.get<double>("report");
    every_ = r.get<std::int64_t>("report sampling");
    if (every_ < 1) r.fail("report sampling", "out of range");
    kept_ = r.get<std::int32_t>("report");
    curve_.t = r.getVector<double>("report samples");
    curve_.F = r.getVector<double>("report samples");
    curve_.u = r.getVector<double>("report samples");
    curve_.reaction = r.getVector<double>("report samples");
    if (curve_.F.size() != curve_.t.size() || curve_.u.size() != curve_.t.size() || curve_.reaction.size() != curve_.t.size())
      r.fail("report samples", "columns of different lengths");
    porosity_ = r.getVector<double>("report porosities");
    splits_ = r.getVector<double>("report crushing samples");
    fines_ = r.getVector<double>("report crushing samples");
    passingBefore_ = r.getVector<double>("report grading");
  }

 private:
  const solver::WallBody& plate(const RunView& v) const { return v.sim.wall(r_.plate); }
  static bool crushing(const RunView& v) { return v.sim.state().crushing.criterion != solver::CrushingOptions::Criterion::None; }

  // Percent passing against sieve size, before and after the loading, on a log axis.
  plot::Chart gradingChart(const std::vector<double>& after) const {
    plot::Chart c;
    c.title = "Grading before and after loading";
    c.x.title = "sieve size [mm]";
    c.x.log = true;
    c.y.title = "passing by mass [%]";
    c.y.min = 0.0;
    c.y.max = 100.0;
    std::vector<double> mm;
    for (double a : sieveApertures()) mm.push_back(1e3 * a);
    c.series.push_back({"before loading", mm, passingBefore_, plot::Rgb{28, 99, 196}, 2.0});
    c.series.push_back({"after loading", mm, after, plot::Rgb{200, 38, 44}, 2.0});
    return c;
  }

  void writeSummary(const RunView& v, const LoadCurveAnalysis& a) const {
    const Scene& s = v.scene;
    const GrainFill* fill = s.fills.empty() ? nullptr : &s.fills.front();
    nlohmann::ordered_json j;
    const solver::SimulationState& st = v.sim.state();
    const bool crushed = st.crushing.criterion != solver::CrushingOptions::Criterion::None;
    j["preset"] = crushed ? r_.preset + "+crushing" : r_.preset;
    j["scene"] = s.file;
    j["seed"] = fill ? fill->seed : 0;
    j["threads"] = v.sim.options().threads;
    j["dt"] = v.sim.dt();
    j["ballast_kn"] = fill ? s.materials[fill->material].kn : s.materials.front().kn;
    const bool area = v.sim.options().shearModel == solver::ShearModel::Area;
    j["shear_model"] = area ? "area" : "paper";
    if (area) j["shear_alpha"] = v.sim.options().shearAlpha;
    int placed = 0, trials = 0;
    for (const FillReport& f : v.fills) placed += f.placed, trials += f.trials;
    j["grains_placed"] = placed;
    j["placement_trials"] = trials;
    j["grains_kept"] = kept_;
    j["h0"] = h0_;
    j["peak_displacement"] = a.peakDisplacement;
    j["residual_displacement"] = a.residualDisplacement;
    j["unloading_stiffness"] = a.unloadingStiffness;
    if (std::isfinite(a.settlementAt100kN)) j["settlement_at_100kN"] = a.settlementAt100kN;
    else j["settlement_at_100kN"] = nullptr;
    j["sliding_fraction_at_peak"] = slidingAtPeak_;
    j["steps"] = v.sim.stepCount();
    j["wall_seconds"] = v.wallSeconds;
    j["restarted"] = v.restarted;
    j["overridden_on_restart_by"] = v.overriddenBy;
    nlohmann::ordered_json phases = nlohmann::ordered_json::array();
    for (size_t i = 0; i < v.stages.size(); ++i) {
      const StageRecord& rec = v.stages[i];
      nlohmann::ordered_json p;
      p["name"] = rec.name;
      p["simulated_time"] = rec.simulatedTime;
      p["steps"] = rec.steps;
      p["wall_seconds"] = rec.wallSeconds;
      p["grains"] = rec.grains;
      p["porosity"] = i < porosity_.size() ? porosity_[i] : 0.0;
      p["stop"] = solver::stopReasonName(rec.reason);
      nlohmann::ordered_json times;
      for (size_t k = 0; k < solver::kStageCount; ++k) times[solver::stageName(static_cast<solver::Stage>(k))] = rec.times.seconds[k];
      p["stage_seconds"] = times;
      phases.push_back(p);
    }
    j["phases"] = phases;
    const solver::Energies& e = st.energy;
    j["energy"] = {{"kinetic", e.kinetic},         {"elastic_normal", e.elasticNormal}, {"elastic_shear", e.elasticShear},
                   {"friction", e.friction},       {"damping", e.damping},              {"removed", e.removed},
                   {"crushing", e.crushing},       {"separated", e.separated},          {"gravity_work", e.gravityWork},
                   {"load_work", e.loadWork},      {"initial", e.initial},              {"balance", e.balance()},
                   {"capped_normal", e.cappedNormal}, {"winkler", e.winkler}, {"stiffness_work", e.stiffnessWork}};
    if (crushed) {
      j["crushing"] = {{"criterion", st.crushing.criterion == solver::CrushingOptions::Criterion::MaxShear ? "max_shear" : "tensile"},
                       {"sigma0", st.crushing.sigma0},
                       {"every", st.crushing.every},
                       {"splits", st.splits},
                       {"fines_mass", st.finesMass},
                       {"released_energy", st.energy.crushing},
                       {"grains_at_end", solver::aliveGrains(v.sim)}};
    }
    writeFileAtomically(v.outDir + "/summary.json", [&](std::ostream& o) { o << j.dump(2) << '\n'; });
  }

  SceneReport r_;
  double loadStart_ = 0.0, plateStart_ = 0.0, h0_ = 0.0;
  double peakF_ = 0.0, slidingAtPeak_ = 0.0;  // the most negative F sampled, and the sliding share there
  std::int64_t every_ = 1;
  int kept_ = 0;
  LoadCurve curve_;
  std::vector<double> porosity_;  // after each finished stage
  std::vector<double> splits_, fines_;  // with the load samples, when crushing is on
  std::vector<double> passingBefore_;   // grading at the start of loading, when crushing is on
};

}  // namespace

std::unique_ptr<Report> makeOedometerReport(const Scene& scene) { return std::make_unique<OedometerReport>(scene.report); }

std::unique_ptr<Report> makeReport(const Scene& scene) {
  switch (scene.report.kind) {
    case SceneReport::Kind::Oedometer: return makeOedometerReport(scene);
    case SceneReport::Kind::None: break;
  }
  return nullptr;
}

}  // namespace ballast::run
