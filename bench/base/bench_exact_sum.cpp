// What a term of the exact sum costs against a plain double sum, on terms like a step's energies
// (spread over 12 decades, both signs), in cache.
#include "ballast/base/exact_sum.hpp"
#include "ballast/base/random.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace {

std::vector<double> terms(int n) {
  ballast::Rng rng(3);
  std::vector<double> x(static_cast<size_t>(n));
  for (double& v : x) v = std::pow(10.0, 12.0 * (ballast::uniform01(rng) - 0.5)) * (ballast::uniform01(rng) < 0.5 ? -1 : 1);
  return x;
}

void BM_ExactSum(benchmark::State& state) {
  const std::vector<double> x = terms(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    ballast::ExactSum s;
    for (double v : x) s.add(v);
    benchmark::DoNotOptimize(s.value());
  }
  // Seconds per term (an inverted rate of terms): shown as e.g. "3.8n".
  state.counters["seconds_per_term"] =
      benchmark::Counter(static_cast<double>(x.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ExactSum)->Arg(16)->Arg(1000)->Arg(100000);

void BM_PlainSum(benchmark::State& state) {
  const std::vector<double> x = terms(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    double s = 0.0;
    for (double v : x) s += v;
    benchmark::DoNotOptimize(s);
  }
  // Seconds per term (an inverted rate of terms): shown as e.g. "3.8n".
  state.counters["seconds_per_term"] =
      benchmark::Counter(static_cast<double>(x.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PlainSum)->Arg(16)->Arg(1000)->Arg(100000);

}  // namespace

BENCHMARK_MAIN();
