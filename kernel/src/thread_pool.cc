#include "thread_pool.h"

#include <algorithm>
#include <chrono>

namespace sixmat {

namespace {

using Clock = std::chrono::steady_clock;

// How long a thread spins before it blocks: longer than the gap between two
// jobs of a step (serial bookkeeping, a few microseconds) and than a step of
// a small world, short enough that a busy machine loses little to it.
constexpr auto kSpinTime = std::chrono::microseconds(200);

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Spins until done() or kSpinTime has passed; true when done() held.
template <class Done>
bool spin_until(Done&& done) {
  const Clock::time_point until = Clock::now() + kSpinTime;
  for (;;) {
    for (int k = 0; k < 64; ++k) {
      if (done()) return true;
      cpu_relax();
    }
    if (Clock::now() >= until) return done();
  }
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
  {
    std::lock_guard<std::mutex> lock(mutex_);
  }
  wake_.notify_all();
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
  // Every worker reports, even one without a part: none may still be reading
  // this job's fields when the next job overwrites them.
  pending_.store(static_cast<int>(workers_.size()), std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_seq_cst);  // publishes the job
  if (sleepers_.load(std::memory_order_seq_cst) > 0) {
    { std::lock_guard<std::mutex> lock(mutex_); }  // a sleeper is inside wait() or sees the bump
    wake_.notify_all();
  }
  const auto [b, e] = part_range(n, parts, 0);
  fn(b, e);
  wait_for_workers();
}

void ThreadPool::wait_for_workers() {
  auto all_done = [this] { return pending_.load(std::memory_order_seq_cst) == 0; };
  if (spin_until(all_done)) return;
  blocked_.fetch_add(1, std::memory_order_relaxed);
  std::unique_lock<std::mutex> lock(mutex_);
  caller_sleeping_.store(true, std::memory_order_seq_cst);
  done_.wait(lock, all_done);
  caller_sleeping_.store(false, std::memory_order_relaxed);
}

void ThreadPool::worker_loop(int index) {
  unsigned seen = 0;
  for (;;) {
    auto new_job = [&] { return generation_.load(std::memory_order_seq_cst) != seen; };
    if (!spin_until(new_job)) {
      blocked_.fetch_add(1, std::memory_order_relaxed);
      std::unique_lock<std::mutex> lock(mutex_);
      sleepers_.fetch_add(1, std::memory_order_seq_cst);
      wake_.wait(lock, new_job);
      sleepers_.fetch_sub(1, std::memory_order_relaxed);
    }
    seen = generation_.load(std::memory_order_acquire);
    if (stop_.load(std::memory_order_acquire)) return;
    const std::function<void(int, int)>* job = job_;
    const int n = job_n_, parts = job_parts_;
    if (index < parts) {
      const auto [b, e] = part_range(n, parts, index);
      (*job)(b, e);
    }
    if (pending_.fetch_sub(1, std::memory_order_seq_cst) == 1 &&
        caller_sleeping_.load(std::memory_order_seq_cst)) {
      { std::lock_guard<std::mutex> lock(mutex_); }
      done_.notify_one();
    }
  }
}

}  // namespace sixmat
