#include "continued_files.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "sixmat/trajectory_writer.h"

namespace sixmat::cli {

namespace {

// FNV-1a of bytes [from, to) of fd, continued from h. A NetCDF trajectory's
// frame count, rewritten in place with every frame, hashes as zeros: the
// rest of the file only grows.
std::uint64_t hash_range(int fd, std::uint64_t from, std::uint64_t to, std::uint64_t h, const std::string& shown,
                         bool netcdf) {
  std::vector<char> buf(1 << 16);
  while (from < to) {
    const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(buf.size(), to - from));
    const ssize_t n = ::pread(fd, buf.data(), want, static_cast<off_t>(from));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(shown + ": cannot read it back: " + (n < 0 ? std::strerror(errno) : "it ends early"));
    if (netcdf) {
      for (std::uint64_t b = std::max(from, kNetcdfFrameCountAt);
           b < std::min(from + static_cast<std::uint64_t>(n), kNetcdfFrameCountAt + kNetcdfFrameCountSize); ++b) {
        buf[static_cast<std::size_t>(b - from)] = 0;
      }
    }
    h = fnv1a(buf.data(), static_cast<std::size_t>(n), h);
    from += static_cast<std::uint64_t>(n);
  }
  return h;
}

std::uint64_t size_of(int fd, const std::string& shown) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw std::runtime_error(shown + ": cannot read its size: " + std::strerror(errno));
  return static_cast<std::uint64_t>(st.st_size);
}

struct Recorded {
  const FileMark* mark;
  const char* what;
};

std::vector<Recorded> recorded(const OutputState& s) {
  std::vector<Recorded> out;
  if (s.trajectory) out.push_back({&*s.trajectory, "trajectory"});
  if (s.metrics) out.push_back({&*s.metrics, "metrics file"});
  return out;
}

}  // namespace

GrowingFile::GrowingFile(const OutputFolder& folder, std::string name, std::uint64_t bytes, std::uint64_t hash)
    : name_(std::move(name)), shown_(folder.join(name_).string()), bytes_(bytes), hash_(hash) {
  fd_ = folder.open_existing(name_, false);
  if (fd_ < 0) throw std::runtime_error(shown_ + ": the file just written is gone");
}

GrowingFile::~GrowingFile() {
  if (fd_ >= 0) ::close(fd_);
}

FileMark GrowingFile::mark(std::int64_t count) {
  const std::uint64_t now = size_of(fd_, shown_);
  if (now < bytes_) throw std::runtime_error(shown_ + ": it shrank while the run wrote it");
  hash_ = hash_range(fd_, bytes_, now, hash_, shown_, is_netcdf_trajectory(name_));
  bytes_ = now;
  return {name_, bytes_, count, hash_};
}

Continuation verify_files(const OutputFolder& folder, const OutputState& state, bool out_given,
                          const std::string& checkpoint) {
  const std::vector<Recorded> files = recorded(state);
  std::vector<int> fds;
  for (const Recorded& f : files) fds.push_back(folder.open_existing(f.mark->name, false));
  struct Closer {
    std::vector<int>& fds;
    ~Closer() {
      for (int fd : fds)
        if (fd >= 0) ::close(fd);
    }
  } closer{fds};
  bool any = false;
  for (int fd : fds) any = any || fd >= 0;
  if (!files.empty() && !any && out_given) return Continuation::Fresh;
  for (std::size_t k = 0; k < files.size(); ++k) {
    const FileMark& m = *files[k].mark;
    const std::string shown = folder.join(m.name).string();
    if (fds[k] < 0) {
      throw CheckpointError(shown + ": the " + files[k].what + " to continue is missing; restore it, or resume " +
                            "with --out naming an empty folder to start fresh files (" + checkpoint + ")");
    }
    const std::uint64_t size = size_of(fds[k], shown);
    const bool shorter = size < m.bytes;
    if (shorter || hash_range(fds[k], 0, m.bytes, kFnvOffset, shown, is_netcdf_trajectory(m.name)) != m.hash) {
      throw CheckpointError(shown + ": the " + files[k].what + " is not the one this checkpoint continues (" +
                            (shorter ? "shorter than at the checkpoint" : "its contents differ") + ", " +
                            checkpoint + "); nothing was changed. Resume with --out naming an empty folder "
                            "to start fresh files");
    }
  }
  return Continuation::Continue;
}

void cut_files(const OutputFolder& folder, const OutputState& state) {
  for (const Recorded& f : recorded(state)) {
    const std::string shown = folder.join(f.mark->name).string();
    const int fd = folder.open_existing(f.mark->name, true);
    if (fd < 0) throw CheckpointError(shown + ": the " + f.what + " to continue vanished");
    const int rc = ::ftruncate(fd, static_cast<off_t>(f.mark->bytes));
    const int err = errno;
    if (rc != 0) {
      ::close(fd);
      throw CheckpointError(shown + ": cannot cut it back to the checkpoint: " + std::strerror(err));
    }
    if (state.trajectory && f.mark == &*state.trajectory && is_netcdf_trajectory(f.mark->name)) {
      // The header's frame count goes back with the frames.
      try {
        set_netcdf_trajectory_frames(fd, f.mark->count, shown);
      } catch (const std::runtime_error& e) {
        ::close(fd);
        throw CheckpointError(e.what());
      }
    }
    ::close(fd);
  }
}

}  // namespace sixmat::cli
