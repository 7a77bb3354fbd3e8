#include "thread_pool.h"

#include <algorithm>

namespace sixmat {

namespace {

// Spin iterations before blocking: with pause at ~40 ns, about half a
// millisecond, longer than the gap between two phases of a step and shorter
// than anything a user would notice as a busy core after a run.
constexpr int kSpins = 1 << 14;

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Part `k` of [0, n) split into `parts`: a pure function of its arguments.
std::pair<int, int> part_range(int n, int parts, int k) {
  const long long begin = static_cast<long long>(n) * k / parts;
  const long long end = static_cast<long long>(n) * (k + 1) / parts;
  return {static_cast<int>(begin), static_cast<int>(end)};
}

}  // namespace

ThreadPool::ThreadPool(int threads) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this, i] { worker_loop(i); });
}

ThreadPool::~ThreadPool() {
  stop_.store(true, std::memory_order_seq_cst);
  generation_.fetch_add(1, std::memory_order_seq_cst);
  generation_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::parallel_for(int n, const std::function<void(int, int)>& fn, int min_per_thread) {
  if (n <= 0) return;
  const int parts = std::clamp(n / std::max(1, min_per_thread), 1, size());
  if (parts == 1) {
    fn(0, n);
    return;
  }
  ++dispatches_;
  job_ = &fn;
  job_n_ = n;
  job_parts_ = parts;
  // Every worker reports back, even one without a part: none may still be
  // reading this job's fields when the next job overwrites them.
  pending_.store(static_cast<int>(workers_.size()), std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_seq_cst);  // publishes the job
  if (sleeping_.load(std::memory_order_seq_cst) > 0) generation_.notify_all();
  const auto [b, e] = part_range(n, parts, 0);
  fn(b, e);
  for (int k = 0;; ++k) {
    const int left = pending_.load(std::memory_order_acquire);
    if (left == 0) break;
    if (k < kSpins) {
      cpu_relax();
      continue;
    }
    // A worker was descheduled (the machine is shared): block until the last
    // one reports. The flag and the re-check make the wake-up race-free.
    caller_sleeping_.store(true, std::memory_order_seq_cst);
    if (pending_.load(std::memory_order_seq_cst) != 0) pending_.wait(left, std::memory_order_acquire);
    caller_sleeping_.store(false, std::memory_order_relaxed);
  }
}

void ThreadPool::worker_loop(int index) {
  unsigned seen = 0;
  for (;;) {
    unsigned g = seen;
    for (int k = 0;; ++k) {
      g = generation_.load(std::memory_order_acquire);
      if (g != seen) break;
      if (k < kSpins) {
        cpu_relax();
        continue;
      }
      sleeping_.fetch_add(1, std::memory_order_seq_cst);
      if (generation_.load(std::memory_order_seq_cst) == seen) generation_.wait(seen, std::memory_order_acquire);
      sleeping_.fetch_sub(1, std::memory_order_seq_cst);
      k = 0;
    }
    seen = g;
    if (stop_.load(std::memory_order_acquire)) return;
    if (index < job_parts_) {
      const auto [b, e] = part_range(job_n_, job_parts_, index);
      (*job_)(b, e);
    }
    if (pending_.fetch_sub(1, std::memory_order_seq_cst) == 1 &&
        caller_sleeping_.load(std::memory_order_seq_cst)) {
      pending_.notify_one();
    }
  }
}

}  // namespace sixmat
