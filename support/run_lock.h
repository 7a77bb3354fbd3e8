// One run at a time on an output folder or a checkpoint: two runs writing
// the same files would leave a mix of both. The lock is flock(LOCK_EX) on a
// small lock file (.sixmat.lock in the output folder, CHECKPOINT.lock beside
// a checkpoint) that holds the holder's process id and command, so a refused
// run can say who holds it. The kernel drops the lock when the process ends,
// however it ends; the file is removed when the lock is let go.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include "sixmat/export.h"

namespace sixmat {

/// Another run holds the lock; the message names it (bad input, exit 2).
class SIXMAT_API LockError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RunLock {
 public:
  /// Takes the lock of `what` (e.g. "the output folder out") through the lock
  /// file `name` in the folder open as `dirfd`, writing `holder` into it.
  /// Throws LockError naming the holder when another process has it.
  RunLock(int dirfd, const std::string& name, const std::string& what, const std::string& holder);
  ~RunLock();
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

 private:
  int dirfd_ = -1;
  int fd_ = -1;
  std::string name_;
};

/// "pid 1234: sixmat run world.toml" for the lock files of this process.
std::string lock_holder(const std::string& command, const std::string& file);

}  // namespace sixmat
