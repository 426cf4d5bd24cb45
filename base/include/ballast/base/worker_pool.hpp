// A fixed set of worker threads for the step loop. A parallel region splits [0, n) into fixed chunks,
// and each free thread claims the next chunk (one atomic counter): a worker the OS has descheduled
// never holds the region up, because the caller's thread (worker 0) and the other workers take its
// share. Which thread computes a chunk therefore varies from run to run, so every result must go to a
// per-item slot and `worker` may only pick per-thread scratch: the bits never depend on the thread
// count or on timing. `forChunks` allocates nothing and never throws; neither may its function.
// Waiting is a short busy spin with the CPU's pause hint (the regions of one step follow each other
// within microseconds), then a futex wait (std::atomic::wait). No sched_yield: a thread that yields
// hands its core to any other runnable process for a whole scheduler tick.
#pragma once

#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

namespace ballast {

class WorkerPool {
 public:
  explicit WorkerPool(int threads = 1);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return static_cast<int>(threads_.size()) + 1; }

  // A chunk size for `n` items that is a multiple of `unit`: `unit`, or larger where that still leaves
  // each thread's share kClaimsPerShare chunks. Every claim and every finished chunk is an atomic
  // operation on a cache line that all threads write, and on a VM a line that moves between cores
  // costs a few hundred cycles: on a 24 100-grain bed, chunks of 8 to 64 items made ~10^4 of them
  // per step. Larger chunks change which items go together, never a result.
  static constexpr int kClaimsPerShare = 16;
  int chunkFor(int n, int unit) const {
    const int per = n / (size() * kClaimsPerShare);
    return per > unit ? per / unit * unit : unit;
  }

  // fn(begin, end, worker) over [0, n) in chunks of `chunk` items, each chunk exactly once, on
  // whichever thread claims it (worker 0 is the caller's thread); returns when all have finished.
  // A job of one chunk runs on the caller alone. Each thread first claims chunks from its own
  // contiguous share (worker w: the w-th of size() equal parts, in order), then from the others' shares:
  // the same items go to the same thread from one region and one step to the next while no thread is
  // held up, so their data stay in that core's cache, and a held-up thread's share is taken by the rest.
  template <class F>
  void forChunks(int n, int chunk, F&& fn) {
    if (n <= 0) return;
    if (threads_.empty() || n <= chunk) {
      fn(0, n, 0);
      return;
    }
    dispatch(&invoke<std::remove_reference_t<F>>, &fn, n, chunk);
  }

 private:
  using Task = void (*)(void*, int begin, int end, int worker);
  template <class F>
  static void invoke(void* f, int begin, int end, int worker) {
    (*static_cast<F*>(f))(begin, end, worker);
  }
  // A region's job. Two slots, by region parity: a late worker may still read the previous region's
  // slot while the caller fills the next one; its claim then fails on the region number.
  struct alignas(64) Region {
    std::atomic<Task> task{nullptr};
    std::atomic<void*> context{nullptr};
    std::atomic<int> n{0}, chunk{1}, chunks{0};
  };
  // Where a thread's share stands: region number << 32 | its next chunk. One cache line each, so
  // that a thread claiming from its own share does not disturb the others'.
  struct alignas(64) Cursor {
    std::atomic<std::uint64_t> at{0};
  };
  void dispatch(Task task, void* context, int n, int chunk);
  void runChunks(int worker);
  bool runShare(std::uint32_t region, const Region& r, int share, int worker);
  void workerLoop(int worker);

  // Laid out by who writes what: each region slot (the caller, once per region; every claim reads it),
  // the caller's flags (once per region; waiting workers poll them) and the finished count (every
  // thread, per chunk) each on cache lines of their own. Sharing a line, a slot or a flag went back and
  // forth between the cores at every chunk, depending only on where the pool happened to be allocated.
  std::vector<std::thread> threads_;
  std::vector<Cursor> cursors_;                // one per thread's share
  Region regions_[2];
  alignas(64) std::atomic<std::uint32_t> region_{0};  // the region under way (0: none yet); only the caller writes it
  std::atomic<std::uint32_t> generation_{0};   // bumped per region, wakes sleeping workers
  std::atomic<bool> stop_{false};
  alignas(64) std::atomic<int> finished_{0};   // chunks of the current region done
};

}  // namespace ballast
