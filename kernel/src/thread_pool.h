// A fork-join pool over contiguous index ranges. Each range is a fixed
// function of (n, threads), and every row is computed alone, so results never
// depend on the thread count (design.md section 6.9).
//
// A step runs a dozen short parallel loops, so a dispatch must cost far less
// than a condition-variable wake-up (tens of microseconds, more on a loaded
// machine): workers spin on an atomic generation counter for a while after
// each job and only then sleep (C++20 atomic wait, a futex on Linux); the
// caller spins the same way for the workers to finish. No lock is taken on
// the way: the job is published by the release store of the generation.
#pragma once

#include <atomic>
#include <functional>
#include <thread>
#include <vector>

namespace sixmat {

class ThreadPool {
 public:
  /// threads <= 0 means every core the machine has.
  explicit ThreadPool(int threads = 1);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  /// Runs fn(begin, end) over [0, n) split into up to size() contiguous parts,
  /// the caller taking the first. Below min_per_thread items per part it runs
  /// fewer parts (a dispatch costs more than a tiny loop). fn must not throw.
  void parallel_for(int n, const std::function<void(int, int)>& fn, int min_per_thread = 512);

  /// Jobs handed to workers so far (for tests and profiles).
  long long dispatches() const { return dispatches_; }

 private:
  void worker_loop(int index);

  std::vector<std::thread> workers_;
  const std::function<void(int, int)>* job_ = nullptr;  // published by generation_
  int job_n_ = 0;
  int job_parts_ = 0;
  long long dispatches_ = 0;
  alignas(64) std::atomic<unsigned> generation_{0};
  std::atomic<int> sleeping_{0};  // workers blocked in generation_.wait
  std::atomic<bool> stop_{false};
  alignas(64) std::atomic<int> pending_{0};  // worker parts not yet finished
  std::atomic<bool> caller_sleeping_{false};
};

}  // namespace sixmat
