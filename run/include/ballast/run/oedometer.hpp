// The paper's large oedometer test (section 4.2) as a scene and its report. The scene
// (examples/oedometer/{soft,medium,stiff}.toml, built into the executable) places grains at random in a
// steel cylinder, lets them fall under magnified gravity with low friction, trims them, puts a steel
// plate with a surcharge on them, lets them settle, then loads the plate with a half sine up to 1.5 MN
// and back. Its [report] records the plate's load and settlement over the loading stage and writes
// the paper's curves, a summary and Fig. 4 and 5.
#pragma once

#include "ballast/run/report.hpp"

#include <string>
#include <limits>
#include <vector>

namespace ballast::run {

// The presets' scene files, as data: "soft", "medium", "stiff".
const std::vector<std::string>& oedometerPresets();
// The scene text of a preset; std::invalid_argument for another name.
const std::string& oedometerPresetScene(const std::string& preset);

// The plate's load and settlement, sampled over the loading stage.
struct LoadCurve {
  std::vector<double> t;         // since the start of loading, s
  std::vector<double> F;         // the plate force in the paper's sign (compression negative), N
  std::vector<double> u;         // the plate's displacement since the start of loading (negative down), m
  std::vector<double> reaction;  // the vertical force of the grains on the plate, N
};

struct LoadCurveAnalysis {
  double peakDisplacement = 0.0;      // most negative u, m
  double residualDisplacement = 0.0;  // u at the end, m
  double unloadingStiffness = 0.0;    // N/m: slope of F against u on the unloading branch while |F| >= peakForce / 2
  // -u where |F| first reaches 0.1 MN (linear between the two samples around it), m; NaN if it never does.
  double settlementAt100kN = std::numeric_limits<double>::quiet_NaN();
};

// Least-squares slope from the sample of the largest |F| on, while |F| stays above half `peakForce`.
LoadCurveAnalysis analyseLoadCurve(const LoadCurve& c, double peakForce);

// 1 - (volume of the grains) / (volume of the cylinder of `radius` from `bottom` up to `top`).
double porosity(const solver::Simulation& sim, double radius, double bottom, double top);

// The highest vertex of the alive grains (-inf without grains).
double topOfGrains(const solver::Simulation& sim);

// The oedometer's report over a run of `scene` ([report] kind = "oedometer"): writes
// load_displacement.csv (t, F, u, plate_reaction), stress_volume.csv (t, sigma, V_over_V0 = (h0 + u) / h0
// with h0 the plate's height over the container's bottom at the start of loading, V_over_V0_paper =
// (h + u) / h with the report's specimen height), summary.json and the figures into the run folder when the
// run finishes.
std::unique_ptr<Report> makeOedometerReport(const Scene& scene);

}  // namespace ballast::run
