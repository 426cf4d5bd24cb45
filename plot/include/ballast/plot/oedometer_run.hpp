// What the oedometer figures need from one `ballast oedometer` run folder, and its reader.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ballast::plot {

struct OedometerRunData {
  std::string dir;
  std::string preset;               // summary.json "preset", "+area shear" appended under that shear model
  std::uint64_t seed = 0;           // summary.json "seed"
  std::optional<double> ballastKn;  // summary.json "ballast_kn" (N/m^3) when present
  std::vector<double> u, F;         // load_displacement.csv: plate displacement (m, negative down), force (N, negative = compression)
  std::vector<double> sigma, volume;  // stress_volume.csv: sigma (Pa, positive in compression), V/V0
};

// Reads DIR/load_displacement.csv (columns t,F,u,plate_reaction; F and u used), DIR/stress_volume.csv
// (t,sigma,V_over_V0; sigma and V_over_V0 used) and DIR/summary.json ("preset" string and "seed"
// non-negative integer required, "ballast_kn" and "shear_model" optional). Throws ballast::InputError naming the file and line:
// missing folder or file, a header without the columns, a row with the wrong number of fields, a field that
// is not a finite number, a file without data rows, invalid JSON, a missing or mistyped summary field.
OedometerRunData readOedometerRun(const std::string& dir);

}  // namespace ballast::plot
