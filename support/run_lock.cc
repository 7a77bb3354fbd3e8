#include "run_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace sixmat {

namespace {

// What the lock file says, on one line, printable (it is shown in a message).
std::string holder_of(int fd) {
  char buf[512];
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string text;
  for (ssize_t k = 0; k < n; ++k) {
    const auto u = static_cast<unsigned char>(buf[k]);
    if (u == '\n') break;
    text += (u >= 0x20 && u < 0x7f) ? buf[k] : '?';
  }
  return text.empty() ? "another process" : text;
}

}  // namespace

RunLock::RunLock(int dirfd, const std::string& name, const std::string& what, const std::string& holder)
    : name_(name) {
  // The file can be removed by the holder between our open and our flock:
  // then the lock we got is on a file nobody else will open, so try again.
  for (int attempt = 0; attempt < 8; ++attempt) {
    const int fd = ::openat(dirfd, name.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) {
      throw LockError(what + ": cannot create its lock file " + name + ": " + std::strerror(errno));
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      const std::string who = holder_of(fd);
      ::close(fd);
      if (err == EWOULDBLOCK) {
        throw LockError(what + " is in use by another sixmat run (" + who +
                        "); wait for it to end, or choose another");
      }
      throw LockError(what + ": cannot lock " + name + ": " + std::strerror(err));
    }
    struct stat held {}, now {};
    if (::fstat(fd, &held) == 0 && ::fstatat(dirfd, name.c_str(), &now, AT_SYMLINK_NOFOLLOW) == 0 &&
        held.st_ino == now.st_ino && held.st_dev == now.st_dev) {
      ::ftruncate(fd, 0);
      const std::string line = holder + "\n";
      if (::pwrite(fd, line.data(), line.size(), 0) < 0) {
        // The lock holds without its note; a refused run then names no one.
      }
      fd_ = fd;
      dirfd_ = ::dup(dirfd);
      return;
    }
    ::close(fd);
  }
  throw LockError(what + ": its lock file " + name + " keeps changing under another process");
}

RunLock::~RunLock() {
  if (fd_ < 0) return;
  // Removed while held, so that no one can lock the file we leave.
  if (dirfd_ >= 0) {
    ::unlinkat(dirfd_, name_.c_str(), 0);
    ::close(dirfd_);
  }
  ::close(fd_);
}

std::string lock_holder(const std::string& command, const std::string& file) {
  char host[256] = "";
  ::gethostname(host, sizeof host - 1);
  return "pid " + std::to_string(::getpid()) + " on " + host + ": sixmat " + command + " " + file;
}

}  // namespace sixmat
