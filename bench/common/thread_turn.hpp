// The compute-bound control of the two-thread benchmarks (issue 16, goal 5): the same work on the
// caller alone, then through a worker pool, timed back to back, so that the two times see the same host.
#pragma once

#include "ballast/base/worker_pool.hpp"
#include "ballast/geom/intersection.hpp"

#include <atomic>
#include <chrono>
#include <thread>

namespace ballast::bench {

// work(begin, end, worker) over [0, items): once on the caller, then on `pool` in chunks of 8; adds the
// two wall times (s) to seconds[0] and seconds[1].
template <class F>
void timeOneThenTwoThreads(WorkerPool& pool, int items, F& work, double seconds[2]) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  work(0, items, 0);
  const auto t1 = Clock::now();
  pool.forChunks(items, 8, work);
  const auto t2 = Clock::now();
  seconds[0] += std::chrono::duration<double>(t1 - t0).count();
  seconds[1] += std::chrono::duration<double>(t2 - t1).count();
}

// How long one cache line takes to go from one thread to another and back (ns), the mean over `trips`
// round trips between the caller and a new thread. On this project's VM it moves between ~100 ns and
// ~350 ns from one stretch of minutes to the next (the host places the two vCPUs near or far), and a
// step on two threads, which hands data between the cores at every stage, moves with it; the
// compute-bound control does not.
inline double crossCoreRoundTripNs(int trips = 100000) {
  alignas(64) std::atomic<int> flag{0};
  std::thread other([&] {
    for (int i = 0; i < trips; ++i) {
      while (flag.load(std::memory_order_acquire) != 2 * i + 1) {
      }
      flag.store(2 * i + 2, std::memory_order_release);
    }
  });
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < trips; ++i) {
    flag.store(2 * i + 1, std::memory_order_release);
    while (flag.load(std::memory_order_acquire) != 2 * i + 2) {
    }
  }
  const auto t1 = std::chrono::steady_clock::now();
  other.join();
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / trips;
}

// A control worker's workspace and result, on cache lines of their own: side by side in an array, one
// worker's result and the other's workspace would share a line that both write at every intersection,
// and the control would measure that instead of the machine.
struct alignas(64) IntersectSlot {
  geom::IntersectWorkspace ws;
  geom::Intersection out;
};

}  // namespace ballast::bench
