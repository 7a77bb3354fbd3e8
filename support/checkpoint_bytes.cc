#include "checkpoint_bytes.h"

#include <fcntl.h>
#include <sys/random.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>

namespace sixmat {

std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t h) {
  const auto* b = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < size; ++k) {
    h ^= b[k];
    h *= 0x100000001b3ULL;
  }
  return h;
}

const char* ByteReader::take(std::size_t size) {
  if (size > left()) fail("it ends early");
  const char* p = data_.data() + pos_;
  pos_ += size;
  return p;
}

void ByteReader::fail(const std::string& why) const {
  throw CheckpointError("the " + what_ + " section is damaged: " + why);
}

std::string_view ByteReader::get_view(std::size_t max_size) {
  const auto n = get<std::uint64_t>();
  if (n > max_size || n > left()) fail("a text of " + std::to_string(n) + " bytes does not fit");
  return std::string_view(take(n), n);
}

void ByteReader::get_doubles(double* x, std::size_t count) {
  const auto n = get<std::uint64_t>();
  if (n != count) {
    fail(std::to_string(n) + " numbers where " + std::to_string(count) + " belong");
  }
  const char* from = take(count * sizeof(double));
  if (count > 0) std::memcpy(x, from, count * sizeof(double));  // x is null for an empty matrix
}

std::vector<double> ByteReader::get_double_vector(std::size_t max_count) {
  const auto n = get<std::uint64_t>();
  if (n > max_count || n > left() / sizeof(double)) {
    fail("an array of " + std::to_string(n) + " numbers does not fit");
  }
  std::vector<double> out(n);
  if (n) std::memcpy(out.data(), take(n * sizeof(double)), n * sizeof(double));
  return out;
}

namespace {

[[noreturn]] void io_failure(const std::filesystem::path& file, const char* what, int err) {
  throw std::runtime_error(file.string() + ": " + what + ": " + std::strerror(err));
}

// 16 hex digits from the kernel's random source.
std::string random_suffix() {
  std::uint64_t x = 0;
  if (::getrandom(&x, sizeof x, 0) != static_cast<ssize_t>(sizeof x)) {
    // No entropy source: time and address bits still make guessing costly.
    x = static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()) ^
        reinterpret_cast<std::uintptr_t>(&x) ^ (static_cast<std::uint64_t>(::getpid()) << 32);
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(x));
  return buf;
}

}  // namespace

void write_file_durably(const std::filesystem::path& file, std::string_view bytes) {
  // The temporary file sits beside the target so that rename() stays within
  // one file system and is atomic there. Its name is unpredictable and it is
  // created, never opened: O_EXCL | O_NOFOLLOW, so a file or link someone
  // planted under a name they guessed is never written through.
  std::filesystem::path tmp;
  int fd = -1;
  for (int attempt = 0; fd < 0 && attempt < 16; ++attempt) {
    tmp = file.string() + ".tmp." + random_suffix();
    fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) io_failure(file, "cannot write", errno);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      io_failure(file, "write failed", err);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    io_failure(file, "fsync failed", err);
  }
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    io_failure(file, "write failed", err);
  }
  if (::rename(tmp.c_str(), file.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    io_failure(file, "cannot rename into place", err);
  }
  // The rename itself is durable only once the folder's entry is on disk.
  std::filesystem::path dir = file.parent_path();
  if (dir.empty()) dir = ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace sixmat
