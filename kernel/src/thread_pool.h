// A fork-join pool over contiguous index ranges. Each range is a fixed
// function of (n, threads), and every row is computed alone, so results never
// depend on the thread count (design.md section 6.9).
//
// Workers block on a condition variable between jobs. A spinning pool (an
// atomic generation counter, workers and caller busy-waiting before they
// block) was tried for issue 8 and measured 3 to 80 times slower per
// dispatch than this one on the shared 2-core machine (load 7 to 10): a
// spinning thread holds a core the other thread of the job needs, while a
// woken sleeper is scheduled at once. The step keeps dispatches few instead.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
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
  /// fewer parts (thread wake-ups cost more than small loops).
  void parallel_for(int n, const std::function<void(int, int)>& fn, int min_per_thread = 512);

  /// Jobs handed to workers so far (for tests and profiles).
  long long dispatches() const { return dispatches_; }

 private:
  void worker_loop(int index);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int, int)>* job_ = nullptr;
  int job_n_ = 0;
  int job_parts_ = 0;
  unsigned generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
  long long dispatches_ = 0;
};

}  // namespace sixmat
