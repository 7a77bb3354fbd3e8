// A fork-join pool over contiguous index ranges. Each range is a fixed
// function of (n, threads), and every row is computed alone, so results never
// depend on the thread count (design.md section 6.9).
//
// Hand-over is hybrid: a worker that finished a job, and the caller waiting
// for the workers, busy-wait for a short, time-bounded while (kSpinTime)
// before they block on a condition variable. A step is a dozen jobs a few
// microseconds apart, so on an idle machine every hand-over after the first
// is caught while spinning (well under a microsecond), where a condition
// variable's wake-up costs 10 to 50 microseconds per job, which on a step of
// a few hundred microseconds ate the whole gain of a second thread (crowd_100
// ran at 0.7x on 2 threads). On a busy machine a spinning thread holds a core
// another thread of the job needs; the bound keeps that cost to one spin per
// job (a pool that only spun was measured 3 to 80 times slower per job than a
// blocking one at load 7 to 10, in issue 8).
#pragma once

#include <atomic>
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
  /// fewer parts (a hand-over costs more than a small loop).
  void parallel_for(int n, const std::function<void(int, int)>& fn, int min_per_thread = 512);

  /// Jobs handed to workers so far (for tests and profiles).
  long long dispatches() const { return dispatches_; }
  /// Hand-overs that ended in a block rather than while spinning (workers
  /// that fell asleep before a job came, and caller waits that blocked).
  long long blocked_waits() const { return blocked_.load(std::memory_order_relaxed); }

 private:
  void worker_loop(int index);
  void wait_for_workers();

  std::vector<std::thread> workers_;
  // The job, written by the caller before generation_ is bumped (release) and
  // read by the workers after they see the bump (acquire).
  const std::function<void(int, int)>* job_ = nullptr;
  int job_n_ = 0;
  int job_parts_ = 0;
  std::atomic<unsigned> generation_{0};
  std::atomic<int> pending_{0};  // workers yet to report on the current job
  std::atomic<bool> stop_{false};
  // Blocking: a thread announces itself in sleepers_ / caller_sleeping_
  // under mutex_, then re-checks its condition inside the wait; whoever
  // changes that condition afterwards sees the announcement and notifies
  // under the mutex, so no wake-up is lost.
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::atomic<int> sleepers_{0};
  std::atomic<bool> caller_sleeping_{false};
  long long dispatches_ = 0;
  std::atomic<long long> blocked_{0};
};

}  // namespace sixmat
