#include "ballast/solver/time_function.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ballast::solver {

double TimeFunction::operator()(double t) const {
  switch (kind) {
    case Kind::Constant:
      return value;
    case Kind::Table: {
      if (times.empty()) return 0.0;
      if (t <= times.front()) return values.front();
      if (t >= times.back()) return values.back();
      const size_t i = static_cast<size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
      const double t0 = times[i - 1], t1 = times[i];
      const double w = t1 > t0 ? (t - t0) / (t1 - t0) : 1.0;
      return values[i - 1] + w * (values[i] - values[i - 1]);
    }
    case Kind::HalfSine:
    case Kind::Haversine:
    case Kind::Vibration: {
      // Pulses and vibrations act on [start, start + duration] and are `base` outside it.
      if (!(duration > 0.0) || t < start || t > start + duration) return base;
      if (kind == Kind::Vibration) return base + amplitude * (1.0 - std::cos(2.0 * std::numbers::pi * frequency * (t - start)));
      const double x = (t - start) / duration;
      const double shape = kind == Kind::HalfSine ? std::sin(std::numbers::pi * x) : 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * x));
      return base + amplitude * shape;
    }
  }
  return 0.0;
}

void save(ByteWriter& w, const TimeFunction& f) {
  w.put(static_cast<std::uint8_t>(f.kind));
  w.put(f.value);
  w.putVector(f.times);
  w.putVector(f.values);
  w.put(f.base), w.put(f.amplitude), w.put(f.start), w.put(f.duration);
  w.put(f.frequency);
}

TimeFunction restoreTimeFunction(ByteReader& r) {
  TimeFunction f;
  f.kind = r.getEnum<TimeFunction::Kind>("time function", 4);
  f.value = r.get<double>("time function");
  f.times = r.getVector<double>("time function table");
  f.values = r.getVector<double>("time function table");
  if (f.times.size() != f.values.size()) r.fail("time function table", "times and values differ in length");
  f.base = r.get<double>("time function"), f.amplitude = r.get<double>("time function");
  f.start = r.get<double>("time function"), f.duration = r.get<double>("time function");
  f.frequency = r.get<double>("time function");
  return f;
}

}  // namespace ballast::solver
