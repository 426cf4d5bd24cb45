#include "ballast/contact/parallel.hpp"

#include <chrono>

namespace ballast::contact {

WorkerPool::WorkerPool(int threads) {
  const int extra = threads > 1 ? threads - 1 : 0;
  threads_.reserve(extra);
  for (int w = 1; w <= extra; ++w) threads_.emplace_back([this, w] { workerLoop(w); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void WorkerPool::dispatch(Task task, void* context) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = task;
    context_ = context;
    pending_.store(static_cast<int>(threads_.size()), std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  task(context, 0);
  // The parallel regions of a step are short and close together: spin (yielding) rather than sleep.
  while (pending_.load(std::memory_order_acquire) != 0) std::this_thread::yield();
}

void WorkerPool::workerLoop(int worker) {
  std::uint64_t seen = 0;
  for (;;) {
    // Spin a little before blocking: the next region of the same step usually starts within microseconds.
    const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(200);
    while (generation_.load(std::memory_order_acquire) == seen && std::chrono::steady_clock::now() < until)
      std::this_thread::yield();
    Task task = nullptr;
    void* context = nullptr;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return generation_.load(std::memory_order_relaxed) != seen; });
      seen = generation_.load(std::memory_order_relaxed);
      if (stop_) return;
      task = task_;
      context = context_;
    }
    task(context, worker);
    pending_.fetch_sub(1, std::memory_order_acq_rel);
  }
}

}  // namespace ballast::contact
