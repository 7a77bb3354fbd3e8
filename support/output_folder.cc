#include "output_folder.h"

#include <fcntl.h>
#include <limits.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

namespace sixmat {

namespace fs = std::filesystem;

namespace {

constexpr const char* kLinkAdvice = "outputs are not written through links inside the output folder "
                                    "(--allow-any-path permits it)";

[[noreturn]] void fail(const std::string& message) { throw OutputPathError(message); }

std::string error_text(int err) { return std::strerror(err); }

// Closes a descriptor when the scope ends, also when a refusal is thrown.
struct Closer {
  int fd;
  ~Closer() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

OutputFolder::OutputFolder(const fs::path& dir, bool allow_any_path)
    : dir_(dir.empty() ? fs::path(".") : dir), allow_any_(allow_any_path) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) {
    // Name the part that stops it: out.csv/sub, where out.csv is a file.
    for (fs::path up = dir_; !up.empty() && up != up.parent_path(); up = up.parent_path()) {
      struct stat st {};
      if (::stat(up.c_str(), &st) == 0) {
        if (!S_ISDIR(st.st_mode)) {
          fail(dir_.string() + ": cannot create the output folder: " + up.string() + " is a file, not a folder");
        }
        break;
      }
    }
    fail(dir_.string() + ": cannot create the output folder: " + ec.message());
  }
  fd_ = ::open(dir_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) fail(dir_.string() + ": cannot open the output folder: " + error_text(errno));
}

OutputFolder::~OutputFolder() {
  if (fd_ >= 0) ::close(fd_);
}

bool OutputFolder::follows(const std::string& /*name*/) const {
  // --allow-any-path: the user takes every path as written, links and all.
  return allow_any_;
}

fs::path OutputFolder::join(const std::string& name) const {
  const fs::path p(name);
  return p.is_absolute() ? p : dir_ / p;
}

void OutputFolder::refuse_link(int dirfd, const std::string& leaf, const std::string& shown) const {
  char target[PATH_MAX + 1];
  const ssize_t n = ::readlinkat(dirfd, leaf.c_str(), target, PATH_MAX);
  const std::string to = n >= 0 ? std::string(target, static_cast<std::size_t>(n)) : "?";
  fail(shown + " is a symbolic link (to " + to + "): " + kLinkAdvice);
}

int OutputFolder::parent_of(const std::string& name, std::string& leaf) const {
  const fs::path p(name);
  // Never climbs out: such names are refused at load, and this walk must
  // not be the one place that forgets it.
  if (p.is_absolute()) fail(name + ": an absolute output path (--allow-any-path permits it)");
  std::vector<std::string> parts;
  for (const auto& part : p) {
    if (part.empty() || part == ".") continue;
    if (part == "..") fail(name + ": leaves the output folder with '..' (--allow-any-path permits it)");
    if (part.native().size() > NAME_MAX) {
      fail(join(name).string() + ": '" + part.string() + "' is longer than " + std::to_string(NAME_MAX) +
           " bytes, the longest name a folder holds");
    }
    parts.push_back(part.string());
  }
  if (parts.empty()) fail(join(name).string() + ": an output needs a file name");
  leaf = parts.back();
  parts.pop_back();
  int dirfd = ::dup(fd_);
  if (dirfd < 0) fail(dir_.string() + ": " + error_text(errno));
  fs::path shown = dir_;
  for (const std::string& part : parts) {
    shown /= part;
    const int next = ::openat(dirfd, part.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (next < 0) {
      const int err = errno;
      struct stat st {};
      const bool exists = ::fstatat(dirfd, part.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0;
      const Closer closer{dirfd};
      if (exists && S_ISLNK(st.st_mode)) refuse_link(dirfd, part, shown.string());
      if (err == ENOENT) fail(shown.string() + ": the output's folder does not exist (create it first)");
      if (exists && !S_ISDIR(st.st_mode)) fail(shown.string() + ": is a file, where the output needs a folder");
      fail(shown.string() + ": cannot open the output's folder: " + error_text(err));
    }
    ::close(dirfd);
    dirfd = next;
  }
  return dirfd;
}

void OutputFolder::check_writable(const std::string& name, bool folder) const {
  const fs::path full = join(name);
  if (follows(name)) {
    // The user's own path, links and all: its folder must exist and be writable.
    const fs::path parent = full.parent_path().empty() ? fs::path(".") : full.parent_path();
    std::error_code ec;
    if (!fs::is_directory(parent, ec)) fail(parent.string() + ": the output's folder does not exist (create it first)");
    if (::access(parent.c_str(), W_OK | X_OK) != 0) fail(parent.string() + ": the output's folder is not writable");
    return;
  }
  std::string leaf;
  const int dirfd = parent_of(name, leaf);
  const Closer closer{dirfd};
  struct stat st {};
  std::string problem;
  if (::fstatat(dirfd, leaf.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0) {
    if (S_ISLNK(st.st_mode)) refuse_link(dirfd, leaf, full.string());
    if (!folder && S_ISDIR(st.st_mode)) problem = "is a folder, where the output is a file";
    else if (folder && !S_ISDIR(st.st_mode)) problem = "is a file, where the output needs a folder";
    else if (::faccessat(dirfd, leaf.c_str(), W_OK, AT_EACCESS) != 0) problem = "is not writable";
  } else if (::faccessat(dirfd, ".", W_OK | X_OK, AT_EACCESS) != 0) {
    problem = "cannot be created: its folder is not writable";
  }
  if (!problem.empty()) fail(full.string() + ": " + problem);
}

int OutputFolder::open_for_writing(const std::string& name, bool append) const {
  const fs::path full = join(name);
  // O_NONBLOCK: a FIFO without a reader fails at once instead of blocking
  // the run; what is not a regular file is refused before a byte is written.
  const int mode = O_WRONLY | O_CREAT | O_CLOEXEC | O_NONBLOCK | (append ? O_APPEND : O_TRUNC);
  int fd = -1;
  if (follows(name)) {
    // With --allow-any-path a link is followed, as the user wrote it; what it
    // names must still be a regular file.
    struct stat st {};
    if (::stat(full.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
      fail(full.string() + ": is not a regular file; outputs are written only into regular files");
    }
    fd = ::open(full.c_str(), mode, 0644);
    if (fd < 0) fail(full.string() + ": cannot write: " + error_text(errno));
  } else {
    std::string leaf;
    const int dirfd = parent_of(name, leaf);
    const Closer closer{dirfd};
    const std::string kind = special_file_kind(dirfd, leaf);
    if (kind == "a symbolic link") refuse_link(dirfd, leaf, full.string());
    if (!kind.empty()) fail(full.string() + ": is " + kind + ", not a regular file; outputs are written only into regular files");
    fd = ::openat(dirfd, leaf.c_str(), mode | O_NOFOLLOW, 0644);
    if (fd < 0) {
      const int err = errno;
      if (special_file_kind(dirfd, leaf) == "a symbolic link") refuse_link(dirfd, leaf, full.string());
      fail(full.string() + ": cannot write: " + error_text(err));
    }
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    fail(full.string() + ": is not a regular file; outputs are written only into regular files");
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  return fd;
}

void OutputFolder::write_file(const std::string& name, std::string_view bytes) const {
  const fs::path full = join(name);
  if (follows(name)) {
    write_file_durably(full, bytes);
    return;
  }
  std::string leaf;
  const int dirfd = parent_of(name, leaf);
  const Closer closer{dirfd};
  if (special_file_kind(dirfd, leaf) == "a symbolic link") refuse_link(dirfd, leaf, full.string());
  write_file_at(dirfd, leaf, full.string(), bytes);
}

int OutputFolder::open_existing(const std::string& name, bool write) const {
  const fs::path full = join(name);
  const int mode = (write ? O_RDWR : O_RDONLY) | O_CLOEXEC;
  if (follows(name)) {
    const int fd = ::open(full.c_str(), mode);
    if (fd < 0 && errno != ENOENT) fail(full.string() + ": cannot open: " + error_text(errno));
    return fd;
  }
  std::string leaf;
  int dirfd = -1;
  try {
    dirfd = parent_of(name, leaf);
  } catch (const OutputPathError&) {
    // A missing folder holds no file; anything else (a link) is refused.
    struct stat st {};
    if (::lstat(full.parent_path().c_str(), &st) != 0) return -1;
    throw;
  }
  const Closer closer{dirfd};
  const int fd = ::openat(dirfd, leaf.c_str(), mode | O_NOFOLLOW | O_NONBLOCK);
  if (fd < 0) {
    const int err = errno;
    struct stat st {};
    if (::fstatat(dirfd, leaf.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISLNK(st.st_mode)) {
      refuse_link(dirfd, leaf, full.string());
    }
    if (err == ENOENT) return -1;
    fail(full.string() + ": cannot open: " + error_text(err));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    fail(full.string() + ": is not a regular file");
  }
  return fd;
}

}  // namespace sixmat
