#include "bounded_read.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <limits>
#include <vector>

namespace sixmat {

namespace {

class Fd {
 public:
  Fd() = default;
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  void reset(int fd) { fd_ = fd; }

 private:
  int fd_ = -1;
};

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a pipe (FIFO)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// Opens `file` and checks it is a regular file of at most max_bytes; returns its size.
std::uint64_t open_checked(const std::filesystem::path& file, std::uint64_t max_bytes, const std::string& what,
                           Fd& fd_out) {
  // O_NONBLOCK: opening a FIFO with no writer would wait forever.
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) {
    const int err = errno;
    throw FileReadError(file.string() + ": cannot open " + what + " (" + std::strerror(err) + ")", false, 0);
  }
  fd_out.reset(fd);
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    throw FileReadError(file.string() + ": cannot read " + what + " (" + std::strerror(err) + ")", false, 0);
  }
  if (!S_ISREG(st.st_mode)) {
    throw FileReadError(file.string() + ": cannot read " + what + ": it is " + kind_of(st.st_mode) +
                            ", not a regular file",
                        false, 0);
  }
  const auto size = static_cast<std::uint64_t>(st.st_size);
  if (size > max_bytes) {
    throw FileReadError(file.string() + ": " + what + " has " + std::to_string(size) + " bytes; the limit is " +
                            std::to_string(max_bytes),
                        true, size);
  }
  // Back to blocking reads: a regular file never blocks, but say so plainly.
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  return size;
}

template <class Sink>
void read_capped(int fd, const std::filesystem::path& file, std::uint64_t max_bytes, const std::string& what,
                 Sink&& sink) {
  std::vector<char> buf(1 << 16);
  std::uint64_t total = 0;
  for (;;) {
    const ssize_t n = ::read(fd, buf.data(), buf.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      throw FileReadError(file.string() + ": cannot read " + what + " (" + std::strerror(err) + ")", false, 0);
    }
    if (n == 0) return;
    total += static_cast<std::uint64_t>(n);
    if (total > max_bytes) {  // it grew while being read
      throw FileReadError(file.string() + ": " + what + " has more than " + std::to_string(max_bytes) +
                              " bytes; the limit is " + std::to_string(max_bytes),
                          true, total);
    }
    sink(buf.data(), static_cast<std::size_t>(n));
  }
}

}  // namespace

std::string read_bounded_file(const std::filesystem::path& file, std::uint64_t max_bytes, const std::string& what) {
  Fd fd;
  const std::uint64_t size = open_checked(file, max_bytes, what, fd);
  std::string out;
  out.reserve(static_cast<std::size_t>(size));
  read_capped(fd.get(), file, max_bytes, what, [&](const char* p, std::size_t n) { out.append(p, n); });
  return out;
}

std::uint64_t regular_file_size(const std::filesystem::path& file, const std::string& what) {
  Fd fd;
  return open_checked(file, std::numeric_limits<std::uint64_t>::max(), what, fd);
}

void read_file_chunks(const std::filesystem::path& file, std::uint64_t max_bytes, const std::string& what,
                      const std::function<void(const char*, std::size_t)>& chunk) {
  Fd fd;
  open_checked(file, max_bytes, what, fd);
  read_capped(fd.get(), file, max_bytes, what, chunk);
}

}  // namespace sixmat
