#include "thread_pool.h"

#include <algorithm>

namespace sixmat {

ThreadPool::ThreadPool(int threads) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this, i] { worker_loop(i); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

namespace {
// Part `k` of [0, n) split into `parts`: a pure function of its arguments.
std::pair<int, int> part_range(int n, int parts, int k) {
  const long long begin = static_cast<long long>(n) * k / parts;
  const long long end = static_cast<long long>(n) * (k + 1) / parts;
  return {static_cast<int>(begin), static_cast<int>(end)};
}
}  // namespace

void ThreadPool::parallel_for(int n, const std::function<void(int, int)>& fn, int min_per_thread) {
  if (n <= 0) return;
  const int parts = std::clamp(n / std::max(1, min_per_thread), 1, size());
  if (parts == 1) {
    fn(0, n);
    return;
  }
  ++dispatches_;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &fn;
    job_n_ = n;
    job_parts_ = parts;
    pending_ = parts - 1;
    ++generation_;
  }
  wake_.notify_all();
  const auto [b, e] = part_range(n, parts, 0);
  fn(b, e);
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return pending_ == 0; });
  job_ = nullptr;
}

void ThreadPool::worker_loop(int index) {
  unsigned seen = 0;
  for (;;) {
    const std::function<void(int, int)>* job;
    int n, parts;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      job = job_;
      n = job_n_;
      parts = job_parts_;
    }
    if (index < parts) {
      const auto [b, e] = part_range(n, parts, index);
      (*job)(b, e);
      std::lock_guard<std::mutex> lock(mutex_);
      if (--pending_ == 0) done_.notify_one();
    }
  }
}

}  // namespace sixmat
