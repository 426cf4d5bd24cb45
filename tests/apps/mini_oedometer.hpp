// A miniature of the soft oedometer preset's scene for the command-line tests (needs BALLAST_SOURCE_DIR).
#pragma once

#include "run_command.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace ballast::test {

// The soft oedometer preset (examples/oedometer/soft.toml) shrunk to a miniature: `grains` grains in a
// fill `height` m deep, trimmed at `trim`, short stages (the vibration: 2 ms at 1 kHz), a small peak load.
// Written to `path`.
struct MiniOedometer {
  int grains = 12;
  double height = 0.25, trim = 0.1;
  double depositionMin = 0.005, depositionMax = 0.01, settleMin = 0.001, settleMax = 0.002;
  double load = 0.004;  // duration of the loading stage and its half sine, s
  int points = 100;
  double peak = 2000.0;  // N
  double unbalanced = 0.02;  // the rest criterion's ratio (its other tests as in the preset)
};

inline std::string miniOedometerScene(const MiniOedometer& m) {
  std::string s = readFile(BALLAST_SOURCE_DIR "/examples/oedometer/soft.toml");
  auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = s.find(from);
    if (at == std::string::npos) throw std::runtime_error("soft.toml has no '" + from + "'");
    s.replace(at, from.size(), to);
  };
  auto num = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", v);
    return std::string(b);
  };
  replace("count = 400", "count = " + std::to_string(m.grains));
  replace("height = 1.0 }", "height = " + num(m.height) + " }");
  replace("time = 3.0\n", "time = " + num(m.depositionMax) + "\n");
  replace("unbalanced = 0.02", "unbalanced = " + num(m.unbalanced));
  replace("min_time = 0.25", "min_time = " + num(m.depositionMin));
  replace("remove_above = 0.18", "remove_above = " + num(m.trim));
  replace("time = 1.0\n", "time = " + num(m.settleMax) + "\n");
  replace("unbalanced = 0.02", "unbalanced = " + num(m.unbalanced));
  replace("min_time = 0.02", "min_time = " + num(m.settleMin));
  // The vibration stage: 2 periods at 1 kHz, then a short rest.
  replace("time = 1.4\n", "time = " + num(m.settleMax + 0.002) + "\n");
  replace("unbalanced = 0.02", "unbalanced = " + num(m.unbalanced));
  replace("min_time = 0.42", "min_time = " + num(m.settleMin + 0.002));
  for (int i = 0; i < 2; ++i) replace("frequency = 50, duration = 0.4,", "frequency = 1000, duration = 0.002,");
  replace("time = 0.5\n", "time = " + num(m.load) + "\n");
  replace("times = [0.25]", "times = [" + num(m.load / 2) + "]");
  replace("amplitude = 1499750.0", "amplitude = " + num(m.peak - 250.0));
  replace("duration = 0.5,", "duration = " + num(m.load) + ",");
  replace("points = 2500", "points = " + std::to_string(m.points));
  replace("peak_force = 1.5e6", "peak_force = " + num(m.peak));
  return s;
}

inline std::string writeMiniOedometer(const std::string& path, const MiniOedometer& m = {}) {
  std::ofstream(path) << miniOedometerScene(m);
  return path;
}

}  // namespace ballast::test
