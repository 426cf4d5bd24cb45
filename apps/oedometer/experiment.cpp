#include "experiment.hpp"

#include "ballast/geom/separation.hpp"
#include "ballast/io/files.hpp"
#include "ballast/io/snapshot.hpp"
#include "ballast/shapegen/random.hpp"

#include <toml++/toml.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace ballast::apps {
namespace {

using geom::Vec3;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); }

// Volume of the grains over the volume of the cylinder up to `height`.
double porosity(const solver::Simulation& sim, double radius, double height) {
  double v = 0.0;
  const auto& b = sim.bodies();
  for (int id = 0; id < b.size(); ++id)
    if (b.alive[id]) v += b.mass[id];
  // mass / density: every grain is ballast
  const double solid = v / sim.state().materials[0].density;
  return 1.0 - solid / (M_PI * radius * radius * height);
}

double topOfGrains(const solver::Simulation& sim) {
  double top = -std::numeric_limits<double>::infinity();
  const auto& b = sim.bodies();
  for (int id = 0; id < b.size(); ++id) {
    if (!b.alive[id]) continue;
    for (const Vec3& v : sim.shapes()[b.shape[id]].vertices) top = std::max(top, b.pose[id].apply(v).z());
  }
  return top;
}

const char* reasonName(solver::StopReason r) {
  switch (r) {
    case solver::StopReason::Steps: return "steps";
    case solver::StopReason::Time: return "time limit";
    case solver::StopReason::Unbalanced: return "low unbalanced force";
    case solver::StopReason::Observer: return "stopped";
  }
  return "?";
}

// Both to the progress stream and to the log file.
struct Log {
  std::FILE* progress;
  std::ofstream file;
  void line(const std::string& s) {
    if (progress) std::fprintf(progress, "%s\n", s.c_str()), std::fflush(progress);
    file << s << '\n' << std::flush;
  }
};

std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0, double e = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c, d, e);
  return buf;
}

}  // namespace

void applyPreset(OedometerConfig& c, const std::string& preset) {
  if (preset == "soft") c.ballastKn = 1.5e11, c.dt = 4.3e-6;
  else if (preset == "medium") c.ballastKn = 1.5e12, c.dt = 1.36e-6;
  else if (preset == "stiff") c.ballastKn = 1.5e13, c.dt = 4.3e-7;
  else throw std::invalid_argument("unknown preset '" + preset + "' (soft, medium, stiff)");
  c.preset = preset;
}

void validate(const OedometerConfig& c, const std::string& file) {
  auto need = [&](bool ok, const char* field, const std::string& why) {
    if (!ok) throw io::InputError(file, 0, std::string(field) + ": " + why);
  };
  auto positive = [&](double v, const char* field) { need(std::isfinite(v) && v > 0.0, field, "must be a positive number"); };
  need(c.grains > 0, "grains", "must be at least 1");
  need(c.placementTrials >= c.grains, "placement_trials", "must be at least the number of grains");
  positive(c.radius, "radius");
  positive(c.fillHeight, "fill_height");
  positive(c.trimHeight, "trim_height");
  need(c.trimHeight < c.fillHeight, "trim_height", "must be below fill_height");
  positive(c.ballastKn, "ballast_kn");
  positive(c.shearRatio, "shear_ratio");
  positive(c.ballastDensity, "ballast_density");
  positive(c.steelKnFactor, "steel_kn_factor");
  positive(c.steelDensity, "steel_density");
  need(c.ballastFriction >= 0 && c.ballastFriction < M_PI / 2, "ballast_friction", "must be an angle in [0, pi/2) rad");
  need(c.steelFriction >= 0 && c.steelFriction < M_PI / 2, "steel_friction", "must be an angle in [0, pi/2) rad");
  need(c.depositionFriction >= 0 && c.depositionFriction < M_PI / 2, "deposition_friction", "must be an angle in [0, pi/2) rad");
  positive(c.dt, "dt");
  need(c.damping >= 0.0 && c.damping < 1.0, "damping", "must be in [0, 1)");
  positive(c.gravity, "gravity");
  positive(c.depositionGravityFactor, "deposition_gravity_factor");
  positive(c.unbalanced, "unbalanced");
  need(c.depositionMinTime >= 0 && c.depositionMinTime <= c.depositionMaxTime, "deposition_min_time", "must be in [0, deposition_max_time]");
  need(c.settleMinTime >= 0 && c.settleMinTime <= c.settleMaxTime, "settle_min_time", "must be in [0, settle_max_time]");
  positive(c.plateThickness, "plate_thickness");
  need(std::isfinite(c.surcharge) && c.surcharge >= 0.0, "surcharge", "must be a force >= 0 N");
  need(std::isfinite(c.peakForce) && c.peakForce > c.surcharge, "peak_force", "must exceed the surcharge");
  positive(c.loadDuration, "load_duration");
  need(c.recordPoints >= 2, "record_points", "must be at least 2");
  need(c.loadDuration / c.dt >= c.recordPoints, "record_points", "more samples than steps in the loading");
  need(c.unloadTail >= 0.0, "unload_tail", "must be >= 0 s");
  need(c.snapshotEvery >= 0, "snapshot_every", "must be >= 0 steps");
  need(c.threads >= 1 && c.threads <= 256, "threads", "must be in 1..256");
  try {
    shapegen::validate(c.shapes);
  } catch (const std::exception& e) {
    throw io::InputError(file, 0, std::string("shapes: ") + e.what());
  }
}

void loadConfig(OedometerConfig& c, const std::string& path) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw io::InputError(path, static_cast<int>(e.source().begin.line), std::string(e.description()));
  } catch (const std::exception& e) {
    throw io::InputError(path, 0, e.what());
  }
  auto line = [](const toml::node& n) { return static_cast<int>(n.source().begin.line); };
  auto number = [&](const toml::node& n, const std::string& key) {
    if (auto v = n.value<double>()) return *v;
    throw io::InputError(path, line(n), key + ": expected a number");
  };
  auto integer = [&](const toml::node& n, const std::string& key) {
    if (auto v = n.as_integer()) return v->get();
    throw io::InputError(path, line(n), key + ": expected an integer");
  };
  for (auto&& [k, node] : root) {
    const std::string key(k.str());
    if (key == "preset") {
      auto s = node.value<std::string>();
      if (!s) throw io::InputError(path, line(node), "preset: expected a string");
      try {
        applyPreset(c, *s);
      } catch (const std::invalid_argument& e) {
        throw io::InputError(path, line(node), std::string("preset: ") + e.what());
      }
    } else if (key == "seed") c.seed = static_cast<std::uint64_t>(integer(node, key));
    else if (key == "threads") c.threads = static_cast<int>(integer(node, key));
    else if (key == "grains") c.grains = static_cast<int>(integer(node, key));
    else if (key == "placement_trials") c.placementTrials = static_cast<int>(integer(node, key));
    else if (key == "scale_min") for (auto& r : c.shapes.scale) r.min = number(node, key);
    else if (key == "scale_max") for (auto& r : c.shapes.scale) r.max = number(node, key);
    else if (key == "radius") c.radius = number(node, key);
    else if (key == "fill_height") c.fillHeight = number(node, key);
    else if (key == "trim_height") c.trimHeight = number(node, key);
    else if (key == "ballast_kn") c.ballastKn = number(node, key);
    else if (key == "shear_ratio") c.shearRatio = number(node, key);
    else if (key == "ballast_friction") c.ballastFriction = number(node, key);
    else if (key == "ballast_density") c.ballastDensity = number(node, key);
    else if (key == "steel_kn_factor") c.steelKnFactor = number(node, key);
    else if (key == "steel_friction") c.steelFriction = number(node, key);
    else if (key == "steel_density") c.steelDensity = number(node, key);
    else if (key == "dt") c.dt = number(node, key);
    else if (key == "damping") c.damping = number(node, key);
    else if (key == "gravity") c.gravity = number(node, key);
    else if (key == "deposition_gravity_factor") c.depositionGravityFactor = number(node, key);
    else if (key == "deposition_friction") c.depositionFriction = number(node, key);
    else if (key == "unbalanced") c.unbalanced = number(node, key);
    else if (key == "deposition_min_time") c.depositionMinTime = number(node, key);
    else if (key == "deposition_max_time") c.depositionMaxTime = number(node, key);
    else if (key == "plate_thickness") c.plateThickness = number(node, key);
    else if (key == "surcharge") c.surcharge = number(node, key);
    else if (key == "settle_min_time") c.settleMinTime = number(node, key);
    else if (key == "settle_max_time") c.settleMaxTime = number(node, key);
    else if (key == "peak_force") c.peakForce = number(node, key);
    else if (key == "load_duration") c.loadDuration = number(node, key);
    else if (key == "record_points") c.recordPoints = static_cast<int>(integer(node, key));
    else if (key == "unload_tail") c.unloadTail = number(node, key);
    else if (key == "snapshot_every") c.snapshotEvery = static_cast<int>(integer(node, key));
    else throw io::InputError(path, line(node), "unknown key '" + key + "'");
  }
  validate(c, path);
}

PlacedGrains placeGrains(const OedometerConfig& c) {
  PlacedGrains out;
  std::vector<double> radius;
  shapegen::Rng rng(shapegen::streamSeed(c.seed, 0xFFFFFFFFFFFFull));  // the positions' own stream
  shapegen::Grain next = shapegen::generateGrain(c.shapes, c.seed, 0);
  while (static_cast<int>(out.poses.size()) < c.grains && out.trials < c.placementTrials) {
    ++out.trials;
    const double r = c.radius * std::sqrt(shapegen::uniform01(rng));
    const double a = 2.0 * M_PI * shapegen::uniform01(rng);
    const double z = c.fillHeight * shapegen::uniform01(rng);
    const geom::Pose pose{next.placed.q, Vec3(r * std::cos(a), r * std::sin(a), z)};
    bool ok = true;
    for (const Vec3& v : next.shape.vertices) {
      const Vec3 w = pose.apply(v);
      if (w.z() < 0.0 || w.z() > c.fillHeight || w.x() * w.x() + w.y() * w.y() > c.radius * c.radius) {
        ok = false;
        break;
      }
    }
    const double rb = next.shape.radius + (next.shape.center).norm();
    for (size_t j = 0; ok && j < out.poses.size(); ++j) {
      if ((out.poses[j].t - pose.t).norm() > rb + radius[j]) continue;
      ok = geom::findSeparation(out.shapes[j], out.poses[j], next.shape, pose).separated;
    }
    if (!ok) continue;
    out.shapes.push_back(next.shape);
    out.poses.push_back(pose);
    radius.push_back(rb);
    next = shapegen::generateGrain(c.shapes, c.seed, out.poses.size());
  }
  return out;
}

OedometerResult runOedometer(const OedometerConfig& c, const std::string& outDir, std::FILE* progress) {
  const auto start = Clock::now();
  OedometerResult res;
  Log log{progress, std::ofstream(outDir + "/oedometer.log")};
  if (!log.file) throw io::OutputError("cannot write " + outDir + "/oedometer.log");
  log.line("ballast oedometer: preset " + c.preset + ", seed " + std::to_string(c.seed) + ", " +
           std::to_string(c.threads) + " thread(s)");

  // 1. Placement.
  auto t = Clock::now();
  PlacedGrains placed = placeGrains(c);
  res.placed = static_cast<int>(placed.poses.size());
  res.trials = placed.trials;
  log.line(fmt("placement: %.0f grains in %.0f trials (%.2f s)", res.placed, res.trials, seconds(t)));
  if (res.placed == 0) throw std::runtime_error("no grain could be placed");

  solver::Material ballast{"ballast", c.ballastKn, c.ballastKn * c.shearRatio, c.depositionFriction, c.ballastDensity};
  const double steelKn = c.steelKnFactor * c.ballastKn;
  solver::Material steel{"steel", steelKn, steelKn * c.shearRatio, c.steelFriction, c.steelDensity};
  solver::SimulationOptions opt;
  opt.dt = c.dt;
  opt.gravity = Vec3(0, 0, -c.depositionGravityFactor * c.gravity);
  opt.damping = c.damping;
  opt.threads = c.threads;
  solver::Simulation sim(placed.shapes, {ballast, steel}, opt);
  for (size_t i = 0; i < placed.poses.size(); ++i) {
    solver::GrainSpec g;
    g.shape = static_cast<int>(i);
    g.material = 0;
    g.pose = placed.poses[i];
    sim.addGrain(g);
  }
  solver::WallSpec floor;
  floor.wall = contact::Wall::plane(Vec3::Zero(), Vec3::UnitZ(), 1);
  floor.name = "floor";
  sim.addWall(floor);
  solver::WallSpec cylinder;
  cylinder.wall = contact::Wall::cylinder(Vec3::Zero(), c.radius, 1);
  cylinder.name = "cylinder";
  sim.addWall(cylinder);
  const auto est = sim.estimateTimeStep();
  log.line(fmt("time step %.3g s (estimate from the stiffest contact and lightest grain: %.3g s, critical %.3g s)",
               c.dt, est.dt, est.critical));

  io::WallDrawing drawing;
  drawing.planeHalfSize = c.radius * 1.05;
  drawing.cylinderTop = std::max(c.trimHeight * 1.2, 0.2);
  io::SnapshotSeries snapshots(outDir, "oedometer", drawing);

  auto phase = [&](const std::string& name, const solver::StopCondition& stop, double height, auto&& observer) {
    PhaseSummary p;
    p.name = name;
    const double t0 = sim.time();
    const std::int64_t s0 = sim.stepCount();
    const auto w0 = Clock::now();
    auto lastReport = Clock::now();
    const solver::StopReason why = sim.run(stop, [&](const solver::Simulation& s) {
      if (seconds(lastReport) > 2.0) {
        lastReport = Clock::now();
        const double rate = static_cast<double>(s.stepCount() - s0) / seconds(w0);
        const double left = stop.time > 0 ? (stop.time - (s.time() - t0)) / s.dt() / rate : 0.0;
        log.line(name + fmt(": t = %.4f s, %.0f steps/s, unbalanced %.3g, ETA <= %.0f s", s.time() - t0, rate,
                            s.measures().unbalanced, left));
      }
      return observer(s);
    });
    p.simulatedTime = sim.time() - t0;
    p.steps = sim.stepCount() - s0;
    p.wallSeconds = seconds(w0);
    p.grains = sim.measures().grains;
    p.porosity = porosity(sim, c.radius, height > 0 ? height : topOfGrains(sim));
    p.stop = reasonName(why);
    log.line(name + fmt(": %.4f s simulated in %.0f steps, %.1f s wall; porosity %.3f; ", p.simulatedTime,
                        static_cast<double>(p.steps), p.wallSeconds, p.porosity) + p.stop);
    res.phases.push_back(p);
  };
  auto none = [](const solver::Simulation&) { return true; };

  // 2. Free fall under magnified gravity with reduced friction.
  solver::StopCondition deposit;
  deposit.time = c.depositionMaxTime;
  deposit.unbalanced = c.unbalanced;
  deposit.minSteps = static_cast<std::int64_t>(c.depositionMinTime / c.dt);
  phase("deposition", deposit, 0.0, none);

  // 3. Trim, plate with surcharge, normal gravity and friction, settle.
  const int removed = sim.removeGrainsAbove(c.trimHeight);
  res.kept = res.placed - removed;
  log.line(fmt("trim: %.0f grains above %.3f m removed, %.0f kept", removed, c.trimHeight, res.kept));
  const double top = topOfGrains(sim);
  solver::WallSpec plate;
  plate.wall = contact::Wall::plane(Vec3(0, 0, top), -Vec3::UnitZ(), 1);
  plate.name = "plate";
  plate.motion = solver::WallMotion::Force;
  plate.mass = c.steelDensity * M_PI * c.radius * c.radius * c.plateThickness;
  plate.force = solver::TimeFunction::constant(c.surcharge);
  const int plateWall = sim.addWall(plate);
  sim.setGravity(Vec3(0, 0, -c.gravity));
  ballast.friction = c.ballastFriction;
  sim.setMaterial(0, ballast);
  auto plateZ = [&] { return sim.pipeline().wall(plateWall).point.z(); };
  solver::StopCondition settle;
  settle.time = c.settleMaxTime;
  settle.unbalanced = c.unbalanced;
  settle.minSteps = static_cast<std::int64_t>(c.settleMinTime / c.dt);
  phase("settling", settle, -1.0, none);
  res.phases.back().porosity = porosity(sim, c.radius, plateZ());

  // 4. Load: half sine up to the peak and back over the loading time.
  const double t0 = sim.time();
  const double z0 = plateZ();
  sim.wallSpec(plateWall).force = solver::TimeFunction::pulse(solver::TimeFunction::Kind::HalfSine, c.surcharge,
                                                               c.peakForce - c.surcharge, t0, c.loadDuration);
  snapshots.write(sim);
  const auto every = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::llround(c.loadDuration / c.dt / c.recordPoints)));
  std::vector<double> ts, fs, us, reaction;
  bool peakShot = false;
  solver::StopCondition load;
  load.time = c.loadDuration + c.unloadTail;
  phase("loading", load, -1.0, [&](const solver::Simulation& s) {
    if ((s.stepCount() % every) == 0) {
      ts.push_back(s.time() - t0);
      fs.push_back(-s.wall(plateWall).appliedForce);  // the paper's sign: compression negative
      us.push_back(plateZ() - z0);
      reaction.push_back(s.wall(plateWall).contactForce.z());
    }
    if (!peakShot && s.time() - t0 >= 0.5 * c.loadDuration) {
      peakShot = true;
      snapshots.write(s);
    }
    if (c.snapshotEvery > 0 && s.stepCount() % c.snapshotEvery == 0) snapshots.write(s);
    return true;
  });
  res.phases.back().porosity = porosity(sim, c.radius, plateZ());
  snapshots.write(sim);

  // Results.
  res.peakDisplacement = 0.0;
  for (double u : us) res.peakDisplacement = std::min(res.peakDisplacement, u);
  res.residualDisplacement = us.empty() ? 0.0 : us.back();
  {
    // Least-squares slope of F against u on the unloading branch while |F| is above half the peak.
    size_t peak = 0;
    for (size_t i = 0; i < fs.size(); ++i)
      if (fs[i] < fs[peak]) peak = i;
    double su = 0, sf = 0, suu = 0, suf = 0;
    int n = 0;
    for (size_t i = peak; i < fs.size(); ++i) {
      if (-fs[i] < 0.5 * c.peakForce) break;
      su += us[i], sf += fs[i], suu += us[i] * us[i], suf += us[i] * fs[i], ++n;
    }
    const double den = n * suu - su * su;
    res.unloadingStiffness = n >= 2 && den > 0 ? (n * suf - su * sf) / den : 0.0;
  }
  res.steps = sim.stepCount();
  res.wallSeconds = seconds(start);

  const double area = M_PI * 0.15 * 0.15;  // the paper's sigma = -F / (pi 0.15^2)
  io::writeFileAtomically(outDir + "/load_displacement.csv", [&](std::ostream& o) {
    o << std::setprecision(10) << "t,F,u,plate_reaction\n";
    for (size_t i = 0; i < ts.size(); ++i) o << ts[i] << ',' << fs[i] << ',' << us[i] << ',' << reaction[i] << '\n';
  });
  io::writeFileAtomically(outDir + "/stress_volume.csv", [&](std::ostream& o) {
    o << std::setprecision(10) << "t,sigma,V_over_V0\n";
    for (size_t i = 0; i < ts.size(); ++i) o << ts[i] << ',' << -fs[i] / area << ',' << (0.15 + us[i]) / 0.15 << '\n';
  });
  io::writeFileAtomically(outDir + "/summary.json", [&](std::ostream& o) {
    o << std::setprecision(10) << "{\n  \"preset\": \"" << c.preset << "\",\n  \"seed\": " << c.seed
      << ",\n  \"threads\": " << c.threads << ",\n  \"dt\": " << c.dt << ",\n  \"ballast_kn\": " << c.ballastKn
      << ",\n  \"grains_placed\": " << res.placed << ",\n  \"placement_trials\": " << res.trials
      << ",\n  \"grains_kept\": " << res.kept << ",\n  \"peak_displacement\": " << res.peakDisplacement
      << ",\n  \"residual_displacement\": " << res.residualDisplacement
      << ",\n  \"unloading_stiffness\": " << res.unloadingStiffness << ",\n  \"steps\": " << res.steps
      << ",\n  \"wall_seconds\": " << res.wallSeconds << ",\n  \"phases\": [";
    for (size_t i = 0; i < res.phases.size(); ++i) {
      const PhaseSummary& p = res.phases[i];
      o << (i ? "," : "") << "\n    {\"name\": \"" << p.name << "\", \"simulated_time\": " << p.simulatedTime
        << ", \"steps\": " << p.steps << ", \"wall_seconds\": " << p.wallSeconds << ", \"grains\": " << p.grains
        << ", \"porosity\": " << p.porosity << ", \"stop\": \"" << p.stop << "\"}";
    }
    o << "\n  ]\n}\n";
  });
  log.line(fmt("done: peak u %.4g m, residual u %.4g m, unloading stiffness %.4g N/m, %.0f steps, %.1f s wall",
               res.peakDisplacement, res.residualDisplacement, res.unloadingStiffness, static_cast<double>(res.steps),
               res.wallSeconds));
  return res;
}

}  // namespace ballast::apps
