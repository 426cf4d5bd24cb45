// A scalar function of simulation time as plain data (so that it can be stored in a checkpoint and
// read from a scene file): a constant, a piecewise-linear table, a single pulse, or a vibration
// A (1 - cos 2 pi f (t - start)) over an interval.
#pragma once

#include "ballast/base/byte_stream.hpp"

#include <vector>

namespace ballast::solver {

struct TimeFunction {
  enum class Kind : unsigned char {
    Constant,  // value
    Table,     // linear between (times[i], values[i]); held constant before the first and after the last
    HalfSine,  // base + amplitude * sin(pi * (t - start) / duration) on [start, start + duration], base outside
    Haversine, // base + amplitude * (1 - cos(2 pi (t - start) / duration)) / 2 on the same interval
    // base + amplitude * (1 - cos(2 pi frequency (t - start))) on [start, start + duration], base outside:
    // a vibration that starts and, after whole periods, ends at rest (no jump in position or speed).
    Vibration,
  };
  Kind kind = Kind::Constant;
  double value = 0.0;  // Constant
  std::vector<double> times, values;  // Table (times ascending)
  double base = 0.0, amplitude = 0.0, start = 0.0, duration = 1.0;  // pulses and Vibration
  double frequency = 0.0;                                           // Vibration, Hz

  static TimeFunction constant(double v) {
    TimeFunction f;
    f.value = v;
    return f;
  }
  static TimeFunction table(std::vector<double> t, std::vector<double> v) {
    TimeFunction f;
    f.kind = Kind::Table;
    f.times = std::move(t);
    f.values = std::move(v);
    return f;
  }
  static TimeFunction pulse(Kind kind, double base, double amplitude, double start, double duration) {
    TimeFunction f;
    f.kind = kind;
    f.base = base;
    f.amplitude = amplitude;
    f.start = start;
    f.duration = duration;
    return f;
  }

  static TimeFunction vibration(double base, double amplitude, double frequency, double start, double duration) {
    TimeFunction f = pulse(Kind::Vibration, base, amplitude, start, duration);
    f.frequency = frequency;
    return f;
  }

  double operator()(double t) const;
};

// Its fields in a byte stream (checkpoints); restoreTimeFunction refuses an unknown kind or a table
// whose columns differ in length.
void save(ByteWriter& w, const TimeFunction& f);
TimeFunction restoreTimeFunction(ByteReader& r);

}  // namespace ballast::solver
