#include "ballast/base/worker_pool.hpp"

#include <algorithm>
#include <chrono>

namespace ballast {
namespace {

inline void cpuPause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

// Spins until `done()` or ~`micros` have passed; true when done.
template <class Done>
bool spinFor(Done&& done, int micros) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(micros);
  for (;;) {
    for (int i = 0; i < 64; ++i) {
      if (done()) return true;
      cpuPause();
    }
    if (std::chrono::steady_clock::now() >= until) return done();
  }
}

// How long a waiting thread spins before it sleeps: a step's regions are microseconds apart, so a
// worker rarely sleeps within a step; between steps (output, observers) it does.
constexpr int kSpinMicros = 200;

}  // namespace

WorkerPool::WorkerPool(int threads) : cursors_(static_cast<size_t>(threads > 1 ? threads : 1)) {
  const int extra = threads > 1 ? threads - 1 : 0;
  threads_.reserve(extra);
  for (int w = 1; w <= extra; ++w) threads_.emplace_back([this, w] { workerLoop(w); });
}

WorkerPool::~WorkerPool() {
  stop_.store(true, std::memory_order_release);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  for (std::thread& t : threads_) t.join();
}

namespace {

// Share w of `chunks` split into `shares` contiguous parts: [shareBegin(w), shareBegin(w + 1)).
int shareBegin(int w, int chunks, int shares) {
  return static_cast<int>(static_cast<std::int64_t>(w) * chunks / shares);
}

}  // namespace

void WorkerPool::dispatch(Task task, void* context, int n, int chunk) {
  const std::uint32_t region = region_.load(std::memory_order_relaxed) + 1;
  Region& r = regions_[region & 1u];
  const int chunks = (n + chunk - 1) / chunk;
  r.task.store(task, std::memory_order_relaxed);
  r.context.store(context, std::memory_order_relaxed);
  r.n.store(n, std::memory_order_relaxed);
  r.chunk.store(chunk, std::memory_order_relaxed);
  r.chunks.store(chunks, std::memory_order_relaxed);
  finished_.store(0, std::memory_order_relaxed);
  // Publishes the slot: a claim that succeeds on this region number reads it after these stores.
  const int shares = static_cast<int>(cursors_.size());
  for (int w = 0; w < shares; ++w)
    cursors_[w].at.store(static_cast<std::uint64_t>(region) << 32 | static_cast<std::uint32_t>(shareBegin(w, chunks, shares)),
                         std::memory_order_release);
  region_.store(region, std::memory_order_release);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  runChunks(0);
  // Only chunks that a worker has claimed and not finished are left to wait for.
  if (!spinFor([&] { return finished_.load(std::memory_order_acquire) == chunks; }, kSpinMicros)) {
    for (int f = finished_.load(std::memory_order_acquire); f != chunks; f = finished_.load(std::memory_order_acquire))
      finished_.wait(f, std::memory_order_acquire);
  }
}

// Claims and runs the chunks left in one share of `region`; false when the region is over (a later
// region's number in the cursor).
bool WorkerPool::runShare(std::uint32_t region, const Region& r, int share, int worker) {
  const int shares = static_cast<int>(cursors_.size());
  std::atomic<std::uint64_t>& cursor = cursors_[share].at;
  std::uint64_t c = cursor.load(std::memory_order_acquire);
  for (;;) {
    if (static_cast<std::uint32_t>(c >> 32) != region) return false;
    const int next = static_cast<int>(c & 0xffffffffu);
    // A stale `c` may come with a slot refilled for a later region; then the claim below fails.
    const int chunks = r.chunks.load(std::memory_order_relaxed);
    if (next >= shareBegin(share + 1, chunks, shares)) return true;
    if (!cursor.compare_exchange_weak(c, c + 1, std::memory_order_acq_rel, std::memory_order_acquire)) continue;
    // Claimed chunk `next` of `region`: the region cannot end before it is finished, so the slot holds.
    const int n = r.n.load(std::memory_order_relaxed), chunk = r.chunk.load(std::memory_order_relaxed);
    const int begin = next * chunk;
    r.task.load(std::memory_order_relaxed)(r.context.load(std::memory_order_relaxed), begin, std::min(n, begin + chunk),
                                           worker);
    if (finished_.fetch_add(1, std::memory_order_acq_rel) + 1 == chunks) finished_.notify_one();
    c = cursor.load(std::memory_order_acquire);
  }
}

void WorkerPool::runChunks(int worker) {
  const std::uint32_t region = region_.load(std::memory_order_acquire);
  if (region == 0) return;
  const Region& r = regions_[region & 1u];
  // Its own share first, then the others' in turn.
  const int shares = static_cast<int>(cursors_.size());
  for (int k = 0; k < shares; ++k)
    if (!runShare(region, r, (worker + k) % shares, worker)) return;
}

void WorkerPool::workerLoop(int worker) {
  std::uint32_t seen = 0;
  for (;;) {
    if (!spinFor([&] { return generation_.load(std::memory_order_acquire) != seen; }, kSpinMicros))
      generation_.wait(seen, std::memory_order_acquire);
    seen = generation_.load(std::memory_order_acquire);
    if (stop_.load(std::memory_order_acquire)) return;
    runChunks(worker);
  }
}

}  // namespace ballast
