// The pool runs every chunk exactly once, with fixed chunk boundaries, on whichever thread is free: a
// worker that is held up (descheduled by the OS) does not hold up the region, the others take its share.
#include "ballast/base/worker_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace ballast {
namespace {

TEST(WorkerPool, EveryItemOnceInFixedChunks) {
  for (int threads : {1, 2, 3}) {
    WorkerPool pool(threads);
    ASSERT_EQ(pool.size(), threads);
    const int n = 1000, chunk = 16;
    std::vector<int> visits(n, 0);
    std::vector<std::atomic<int>> perWorker(threads);
    std::atomic<int> badBounds{0};
    for (int repeat = 0; repeat < 50; ++repeat) {
      pool.forChunks(n, chunk, [&](int begin, int end, int w) {
        // One thread: the caller runs the whole range at once.
        const int last = threads == 1 ? n : std::min(n, begin + chunk);
        if (begin % chunk != 0 || end != last || w < 0 || w >= threads) ++badBounds;
        for (int i = begin; i < end; ++i) ++visits[i];
        ++perWorker[w];
      });
    }
    EXPECT_EQ(badBounds.load(), 0);
    for (int i = 0; i < n; ++i) EXPECT_EQ(visits[i], 50) << i;
    int chunks = 0;
    for (auto& c : perWorker) chunks += c.load();
    EXPECT_EQ(chunks, threads == 1 ? 50 : 50 * 63);
  }
}

TEST(WorkerPool, SmallJobsStayOnTheCaller) {
  WorkerPool pool(3);
  int workerSeen = -1, calls = 0;
  pool.forChunks(10, 16, [&](int begin, int end, int w) {
    EXPECT_EQ(begin, 0);
    EXPECT_EQ(end, 10);
    workerSeen = w;
    ++calls;
  });
  EXPECT_EQ(workerSeen, 0);
  EXPECT_EQ(calls, 1);
}

TEST(WorkerPool, AHeldUpWorkersShareIsTakenByTheCaller) {
  // The first chunk a worker thread claims blocks until the caller has run every other chunk. With chunks
  // dealt to threads in a fixed pattern the caller could never run the worker's share and this would time
  // out; with claiming, the caller runs all the rest and the region ends.
  WorkerPool pool(2);
  for (int repeat = 0; repeat < 20; ++repeat) {
    const int chunks = 64;
    std::atomic<int> byCaller{0}, byWorker{0};
    std::atomic<bool> timedOut{false};
    pool.forChunks(chunks, 1, [&](int, int, int w) {
      if (w == 0) {
        ++byCaller;
        return;
      }
      if (byWorker++ > 0) return;
      const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
      while (byCaller.load() + 1 < chunks)
        if (std::chrono::steady_clock::now() > until) {
          timedOut = true;
          break;
        }
    });
    ASSERT_FALSE(timedOut) << "repeat " << repeat;
    EXPECT_EQ(byCaller.load() + byWorker.load(), chunks);
    EXPECT_LE(byWorker.load(), 1);
  }
}

}  // namespace
}  // namespace ballast
