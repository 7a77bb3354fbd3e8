#include "file_write.h"

#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>

namespace sixmat {

namespace {

[[noreturn]] void io_failure(const std::string& shown, const char* what, int err) {
  throw std::runtime_error(shown + ": " + what + ": " + std::strerror(err));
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

// Opens the folder that holds `file` as the user wrote it (links and all) and
// puts the file's own name in `leaf`; the caller closes the descriptor.
int open_folder_of(const std::filesystem::path& file, std::string& leaf) {
  leaf = file.filename().string();
  if (leaf.empty() || leaf == "." || leaf == "..") {
    throw OutputPathError(file.string() + ": names a folder, not a file");
  }
  const std::filesystem::path dir =
      file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
  const int dirfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dirfd < 0) io_failure(file.string(), "cannot open its folder", errno);
  return dirfd;
}

void refuse_special(int dirfd, const std::string& leaf, const std::string& shown) {
  const std::string kind = special_file_kind(dirfd, leaf);
  if (!kind.empty()) {
    throw OutputPathError(shown + ": is " + kind +
                          ", not a regular file; it is neither written nor replaced");
  }
}

}  // namespace

std::string special_file_kind(int dirfd, const std::string& leaf) {
  struct stat st {};
  if (::fstatat(dirfd, leaf.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) return "";
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISLNK(st.st_mode)) return "a symbolic link";
  if (S_ISFIFO(st.st_mode)) return "a FIFO";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "a device node";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  if (S_ISDIR(st.st_mode)) return "a folder";
  return "not a regular file";
}

void write_file_at(int dirfd, const std::string& leaf, const std::string& shown,
                   std::string_view bytes) {
  refuse_special(dirfd, leaf, shown);
  // The temporary file sits beside the target so that rename() stays within
  // one file system and is atomic there. Its name is unpredictable and it is
  // created, never opened, so a file or link someone planted under a name
  // they guessed is never written through.
  std::string tmp;
  int fd = -1;
  for (int attempt = 0; fd < 0 && attempt < 16; ++attempt) {
    tmp = leaf + ".tmp." + random_suffix();
    fd = ::openat(dirfd, tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) io_failure(shown, "cannot write", errno);
  auto give_up = [&](const char* what, int err) {
    ::close(fd);
    ::unlinkat(dirfd, tmp.c_str(), 0);
    io_failure(shown, what, err);
  };
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      give_up("write failed", errno);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) give_up("fsync failed", errno);
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlinkat(dirfd, tmp.c_str(), 0);
    io_failure(shown, "write failed", err);
  }
  // Looked at again just before the rename: what was planted meanwhile is
  // refused as well.
  try {
    refuse_special(dirfd, leaf, shown);
  } catch (...) {
    ::unlinkat(dirfd, tmp.c_str(), 0);
    throw;
  }
  if (::renameat(dirfd, tmp.c_str(), dirfd, leaf.c_str()) != 0) {
    const int err = errno;
    ::unlinkat(dirfd, tmp.c_str(), 0);
    io_failure(shown, "cannot rename into place", err);
  }
  // The rename itself is durable only once the folder's entry is on disk.
  ::fsync(dirfd);
}

void write_file_durably(const std::filesystem::path& file, std::string_view bytes) {
  std::string leaf;
  const int dirfd = open_folder_of(file, leaf);
  try {
    write_file_at(dirfd, leaf, file.string(), bytes);
  } catch (...) {
    ::close(dirfd);
    throw;
  }
  ::close(dirfd);
}

int open_file_for_writing(const std::filesystem::path& file, bool append) {
  std::string leaf;
  const int dirfd = open_folder_of(file, leaf);
  int fd = -1;
  try {
    refuse_special(dirfd, leaf, file.string());
    // O_NOFOLLOW and O_NONBLOCK: a link or FIFO planted after the check fails
    // the open (or opens without blocking) and is refused by fstat below.
    const int mode = O_WRONLY | O_CREAT | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK | (append ? O_APPEND : O_TRUNC);
    fd = ::openat(dirfd, leaf.c_str(), mode, 0644);
    if (fd < 0) {
      const int err = errno;
      refuse_special(dirfd, leaf, file.string());
      io_failure(file.string(), "cannot write", err);
    }
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
      throw OutputPathError(file.string() + ": is not a regular file; it is neither written nor replaced");
    }
    // Writes may block as on any regular file.
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  } catch (...) {
    if (fd >= 0) ::close(fd);
    ::close(dirfd);
    throw;
  }
  ::close(dirfd);
  return fd;
}

}  // namespace sixmat
